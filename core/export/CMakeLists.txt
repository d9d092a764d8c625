weldcell_add_module(export
  SOURCES TrajectoryDocument.cpp RapidWriter.cpp CsvWriter.cpp JsonTrajectory.cpp ExportGate.cpp SequenceDocument.cpp
  DEPENDS weldcell_planning
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
