# weldcell_widgets: the Qt6 widgets of the application. VTK is used for rendering only, through
# our own native-window bridge (never VTK::GUISupportQt, which Debian builds for Qt5).
set(CMAKE_AUTOMOC ON)
add_library(weldcell_widgets STATIC
  QtWidgetsFwd.hpp
  clouds/CloudPanel.hpp clouds/CloudPanel.cpp
  document/CellDocument.hpp document/CellDocument.cpp document/CellEditCommand.hpp
  document/CellEditCommand.cpp document/CellSelection.hpp document/ObjectRef.hpp
  export/ExportDialog.hpp export/ExportDialog.cpp
  flow/FlowDocks.hpp flow/FlowDocks.cpp flow/WeldDocks.hpp flow/WeldDocks.cpp
  goals/CollisionCache.hpp goals/CollisionCache.cpp goals/GoalHandle.hpp goals/GoalHandle.cpp
  goals/GoalsPanel.hpp goals/GoalsPanel.cpp goals/JogPanel.hpp goals/JogPanel.cpp
  planning/ComparisonPanel.hpp planning/ComparisonPanel.cpp planning/PlanJob.hpp planning/PlanJob.cpp
  planning/PlanStatusText.hpp planning/PlanStatusText.cpp planning/PlannedPath.hpp planning/PlanningPanel.hpp
  planning/PlanningPanel.cpp
  plots/BoxPlotWidget.hpp plots/BoxPlotWidget.cpp plots/PlotWidget.hpp plots/PlotWidget.cpp
  plots/TrajectoryPlotsPanel.hpp plots/TrajectoryPlotsPanel.cpp
  properties/FieldForm.hpp properties/FieldForm.cpp properties/PropertiesPanel.hpp
  properties/PropertiesPanel.cpp properties/ProcedureFields.hpp properties/ProcedureFields.cpp
  registration/CropBoxActor.hpp registration/CropBoxActor.cpp registration/CropBoxEditor.hpp
  registration/CropBoxEditor.cpp registration/CropBoxHandle.hpp registration/CropBoxHandle.cpp
  registration/RegistrationPanel.hpp registration/RegistrationPanel.cpp
  registration/RegistrationPanelForms.cpp
  scene/CellScene.hpp scene/CellScene.cpp scene/CloudActor.hpp scene/CloudActor.cpp scene/CloudDetail.hpp
  scene/CloudDetail.cpp scene/CloudLayer.hpp scene/CloudLayer.cpp scene/MeshDetail.hpp scene/MeshDetail.cpp
  scene/RobotActors.hpp scene/RobotActors.cpp scene/TrailLayer.hpp scene/TrailLayer.cpp scene/VtkConvert.hpp
  scene/VtkConvert.cpp scene/WeldPathLayer.hpp scene/WeldPathLayer.cpp
  shell/AboutDialog.hpp shell/AboutDialog.cpp shell/Appearance.hpp shell/Appearance.cpp
  shell/AutosaveController.hpp shell/AutosaveController.cpp shell/DockTitles.hpp shell/DockTitles.cpp
  shell/FileImport.hpp shell/FileImport.cpp shell/LogDock.hpp shell/LogDock.cpp shell/MainWindow.hpp
  shell/MainWindow.cpp shell/ProjectOpener.hpp shell/ProjectOpener.cpp shell/SceneTreeDock.hpp
  shell/SceneTreeDock.cpp shell/Translations.hpp shell/Translations.cpp
  tasks/BackgroundTask.hpp tasks/BackgroundTask.cpp tasks/BlockingTask.hpp tasks/BlockingTask.cpp
  timeline/TimelineBar.hpp timeline/TimelineBar.cpp timeline/TimelinePanel.hpp timeline/TimelinePanel.cpp
  viewport/FpsBenchmark.hpp viewport/FpsBenchmark.cpp viewport/GroundGrid.hpp viewport/GroundGrid.cpp
  viewport/ViewRay.hpp viewport/ViewRay.cpp viewport/Viewport.hpp viewport/Viewport.cpp
  viewport/ViewportWindow.hpp viewport/ViewportWindow.cpp
  weld/ProgramPanel.hpp weld/ProgramPanel.cpp weld/RotationMapPanel.hpp weld/RotationMapPanel.cpp
  weld/RotationMapWidget.hpp weld/RotationMapWidget.cpp weld/WeldJobs.hpp weld/WeldJobs.cpp weld/WeldStatusText.hpp weld/WeldStatusText.cpp
  weld/WeldWorkbench.hpp weld/WeldWorkbench.cpp)
add_library(weldcell::widgets ALIAS weldcell_widgets)
weldcell_configure_target(weldcell_widgets)
weldcell_precompile_headers(weldcell_widgets <QObject> <QString> <QWidget>)
# Included as "widgets/shell/MainWindow.hpp" (the include root is the repository's), so that
# "common/…", "export/…" and "planning/…" name core's folders only.
target_include_directories(weldcell_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(weldcell_widgets
  PUBLIC weldcell_core Qt6::Widgets Qt6::OpenGL
  PRIVATE ${VTK_LIBRARIES})
# Compiled with no Qt keywords clash: VTK and Qt both fine with signals/slots macros.
vtk_module_autoinit(TARGETS weldcell_widgets MODULES ${VTK_LIBRARIES})
