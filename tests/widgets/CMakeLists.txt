# QtTest for the widgets; render tests need a display (scripts/run-tests uses Xvfb).
set(CMAKE_AUTOMOC ON)
function(weldcell_add_qtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} QtTestMain.hpp)
  weldcell_configure_target(${name})
  target_link_libraries(${name} PRIVATE weldcell_widgets Qt6::Test ${VTK_LIBRARIES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE WELDCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             WELDCELL_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
  add_test(NAME ${name} COMMAND ${name} -platform xcb)
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 120
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config-${name}")
endfunction()

file(GLOB _qtests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
foreach(src IN LISTS _qtests)
  get_filename_component(_n ${src} NAME_WE)
  if(_n MATCHES "Render")
    set(_labels "widgets;render")
  else()
    set(_labels "widgets")
  endif()
  weldcell_add_qtest(widgets_${_n} SOURCES ${src} LABELS ${_labels})
endforeach()

# Tests that plan for real or render a million points: more time on a loaded machine.
set_tests_properties(widgets_PlanningPanelTest PROPERTIES TIMEOUT 600 LABELS "widgets;slow")
set_tests_properties(widgets_TrajectoryRenderTest widgets_TimelinePanelTest widgets_ExportDialogTest PROPERTIES TIMEOUT 500)
set_tests_properties(widgets_ComparisonPanelTest PROPERTIES TIMEOUT 600 LABELS "widgets;slow")
