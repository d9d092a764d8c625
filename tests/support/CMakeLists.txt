# assimp 5.2 as the independent reference reader the mesh tests and bench_meshload compare
# WeldCell's own readers with (tests and benchmarks only: nothing WeldCell ships links assimp).
add_library(weldcell_assimp_reference STATIC AssimpMesh.cpp)
weldcell_configure_target(weldcell_assimp_reference)
target_include_directories(weldcell_assimp_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(weldcell_assimp_reference PUBLIC weldcell_geometry PRIVATE assimp::assimp)
