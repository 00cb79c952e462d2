# freecut_engine: the headless entity-component runtime (registry, transforms,
# mass properties, Bullet physics, input, slicing, undo, lifetime). No window
# or GL: the renderer is freecut_render (render.cmake).
file(GLOB FREECUT_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(freecut_engine STATIC ${FREECUT_ENGINE_SOURCES})
add_library(freecut::engine ALIAS freecut_engine)
target_include_directories(freecut_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(freecut_engine PUBLIC freecut_cut freecut_gltf glm::glm PRIVATE freecut_warnings)
# The slice system makes a large cut's pieces' physical meshes on two threads.
find_package(Threads REQUIRED)
target_link_libraries(freecut_engine PRIVATE Threads::Threads)

# Bullet: its headers only in engine/src (components stay plain data).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
target_link_libraries(freecut_engine PRIVATE PkgConfig::BULLET)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/render.cmake)
endif()
