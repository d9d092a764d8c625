weldcell_add_module(export
  SOURCES TrajectoryDocument.cpp ExportFormat.cpp RapidWriter.cpp CsvWriter.cpp JsonTrajectory.cpp ExportGate.cpp SequenceDocument.cpp
          WeldProgramDocument.cpp WeldProgramRapid.cpp WeldProgramTable.cpp
  DEPENDS weldcell_planning weldcell_weld
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
# Internals: "export/detail/X.hpp" from private/, an include root of this target only.
target_include_directories(weldcell_export PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
