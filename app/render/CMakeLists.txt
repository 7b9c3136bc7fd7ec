# The OpenGL renderer (scene, meshes, camera, overlays, picking), shared by the viewport and
# `evmc render` (offscreen surface).
evmc_add_library(render DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/camera.cpp src/cube_mesh.cpp src/offscreen_renderer.cpp src/overlay.cpp src/picking.cpp
    src/renderer.cpp src/scene.cpp
    include/evmc/render/camera.h include/evmc/render/cube_mesh.h include/evmc/render/offscreen_renderer.h
    include/evmc/render/overlay.h include/evmc/render/picking.h include/evmc/render/renderer.h
    include/evmc/render/scene.h
  PUBLIC evmc::core Qt6::Gui Qt6::OpenGL)
