# Qt Linguist translations, compiled at build time and embedded as :/i18n/weldcell_<lang>.qm.
# Update the .ts files from the sources with: cmake --build build/dev --target update_translations
# The widgets' sources are passed with absolute paths: Qt 6.4's lupdate project resolves the
# target's relative SOURCES against this folder, finds none and would empty the .ts files.
get_target_property(_widget_sources weldcell_widgets SOURCES)
list(TRANSFORM _widget_sources PREPEND ${PROJECT_SOURCE_DIR}/widgets/ REGEX "^[^/]")
list(FILTER _widget_sources INCLUDE REGEX "\\.(cpp|hpp)$")
qt6_add_translations(weldcell_widgets
  TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/weldcell_de.ts
  SOURCES ${_widget_sources}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete)
