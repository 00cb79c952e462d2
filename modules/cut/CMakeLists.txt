# freecut_cut: the cutting core. Depends on GLM and the standard library only (its constrained
# Delaunay triangulation is its own, src/cdt.cpp; CGAL is only the tests' oracle for it).
file(GLOB FREECUT_CUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(freecut_cut STATIC ${FREECUT_CUT_SOURCES})
add_library(freecut::cut ALIAS freecut_cut)
target_include_directories(freecut_cut PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Threads: the helper thread that builds the caps beside the split (src/background.cpp).
find_package(Threads REQUIRED)
target_link_libraries(freecut_cut PUBLIC glm::glm Threads::Threads PRIVATE freecut_warnings)
if(FREECUT_ASSERTS)
  target_compile_definitions(freecut_cut PUBLIC FREECUT_ENABLE_ASSERTS=1)
endif()

# The exact predicates' error-free transformations and error bounds assume every product is rounded
# on its own: no fused multiply-add the compiler picks (std::fma, where meant, is explicit).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/exact_predicates.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
