weldcell_add_module(common
  SOURCES AtomicFile.cpp Diagnostics.cpp InputFile.cpp NiceTicks.cpp PlyHeader.cpp
  DEPENDS Threads::Threads)
