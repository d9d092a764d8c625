// The German translation is compiled into the binary and translates the shell.
#include <QAction>
#include <QMenuBar>

#include "QtTestMain.hpp"
#include "shell/MainWindow.hpp"
#include "shell/Translations.hpp"

class TranslationsTest : public QObject {
  Q_OBJECT

 private slots:
  void germanTranslatesTheMenus() {
    QCOMPARE(weldcell::widgets::installTranslations(*qApp, "de"), QString("de"));
    weldcell::widgets::MainWindow w;
    QStringList menus;
    for (QAction* a : w.menuBar()->actions()) menus << a->text().remove('&');
    QCOMPARE(menus, (QStringList{"Datei", "Bearbeiten", "Ansicht", "Planung", "Hilfe"}));
  }

  void germanTranslatesTheCropBoxEditor() {
    QCOMPARE(weldcell::widgets::installTranslations(*qApp, "de"), QString("de"));
    QCOMPARE(QCoreApplication::translate("weldcell::widgets::CropBoxEditor", "Show crop box"), QString("Zuschnittquader zeigen"));
    const QString tip = QCoreApplication::translate(
        "weldcell::widgets::CropBoxEditor", "In the 3D view, drag a sphere to move that face of the box, the cube to move the whole box");
    QVERIFY2(tip.startsWith("In der 3D-Ansicht"), qPrintable(tip));
  }

  void unknownLanguageFallsBackToEnglish() {
    QCOMPARE(weldcell::widgets::installTranslations(*qApp, "xx"), QString("en"));
  }
};

WELDCELL_QTEST_MAIN(TranslationsTest)
#include "TranslationsTest.moc"
