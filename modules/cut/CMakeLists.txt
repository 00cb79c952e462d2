# freecut_cut: the cutting core. Depends on GLM and the standard library only
# (src/cdt_cgal.cpp alone uses the triangulation backend, CGAL).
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

# The triangulation backend: CGAL (header-only in 5.5), included by src/cdt_cgal.cpp alone. Its usage
# requirements (-frounding-math, CGAL_USE_GMPXX) reach every file of the library, harmlessly; it links
# GMP and MPFR. GLOBAL because static freecut_cut passes CGAL's link dependencies (Boost::boost,
# Threads::Threads) on to the targets in other directories that link freecut_cut.
find_package(CGAL REQUIRED GLOBAL)
target_link_libraries(freecut_cut PRIVATE CGAL::CGAL)
