#pragma once
/// @file
/// @brief QtTest main that sets VTK's OpenGL surface format before the QApplication exists.

#include <QApplication>
#include <QSurfaceFormat>
#include <QtTest>

#include "widgets/viewport/Viewport.hpp"

#define WELDCELL_QTEST_MAIN(TestObject)                                                 \
  int main(int argc, char** argv) {                                                     \
    QSurfaceFormat::setDefaultFormat(weldcell::widgets::Viewport::defaultFormat());      \
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);                             \
    QApplication app(argc, argv);                                                       \
    QApplication::setOrganizationName("WeldCellTests");                                 \
    QApplication::setApplicationName(#TestObject);                                      \
    TestObject tc;                                                                      \
    QTEST_SET_MAIN_SOURCE_PATH                                                          \
    return QTest::qExec(&tc, argc, argv);                                               \
  }
