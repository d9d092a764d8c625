weldcell_add_module(common
  SOURCES AtomicFile.cpp DataPaths.cpp Diagnostics.cpp InputFile.cpp IsolatedCall.cpp NiceTicks.cpp PlyHeader.cpp
  DEPENDS Threads::Threads)
