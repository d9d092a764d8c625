# weldcell_widgets: the Qt6 widgets of the application. VTK is used for rendering only, through
# our own native-window bridge (never VTK::GUISupportQt, which Debian builds for Qt5).
set(CMAKE_AUTOMOC ON)
file(GLOB_RECURSE WELDCELL_WIDGETS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(weldcell_widgets STATIC ${WELDCELL_WIDGETS_SOURCES})
add_library(weldcell::widgets ALIAS weldcell_widgets)
weldcell_configure_target(weldcell_widgets)
weldcell_precompile_headers(weldcell_widgets <QObject> <QString> <QWidget>)
target_include_directories(weldcell_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(weldcell_widgets
  PUBLIC weldcell_core Qt6::Widgets Qt6::OpenGL
  PRIVATE ${VTK_LIBRARIES})
# Compiled with no Qt keywords clash: VTK and Qt both fine with signals/slots macros.
vtk_module_autoinit(TARGETS weldcell_widgets MODULES ${VTK_LIBRARIES})
