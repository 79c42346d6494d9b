# Sensor backends. Each engine sits behind one class; RTC* and GL* types stay in
# its .cpp. Both take the same SceneGeometry (renderers/common).

add_library(vireloc_render_common INTERFACE)
target_include_directories(vireloc_render_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vireloc_render_common INTERFACE Eigen3::Eigen vireloc)

vireloc_module(NAME vireloc_embree DIR embree
  PUBLIC_DEPS vireloc_render_common PRIVATE_DEPS embree)
vireloc_module(NAME vireloc_osmesa DIR osmesa
  PUBLIC_DEPS vireloc_render_common PRIVATE_DEPS PkgConfig::OSMESA)
