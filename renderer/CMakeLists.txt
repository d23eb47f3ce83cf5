# The rendering library: knows scenes, light transport and images; nothing
# of processes, sockets or the wire.
add_library(bdlc_renderer
  core/transform.cc
  core/sha256.cc
  sampling/distribution.cc
  textures/texture.cc
  textures/bitmap_file.cc
  textures/bitmap_texture.cc
  textures/mip_map.cc
  materials/fresnel.cc
  materials/microfacet.cc
  materials/diffuse.cc
  materials/phong.cc
  materials/ward.cc
  materials/conductor.cc
  materials/plastic.cc
  materials/dielectric.cc
  materials/twosided.cc
  lights/area_light.cc
  lights/delta_lights.cc
  lights/environment_light.cc
  camera/camera.cc
  camera/pixel_filter.cc
  geometry/accel.cc
  geometry/shape.cc
  geometry/surface_hit.cc
  scene/spectrum.cc
  scene/scene.cc
  scene/loader/file_locator.cc
  scene/loader/scene_object.cc
  scene/loader/mitsuba_xml.cc
  scene/loader/ior_tables.cc
  scene/loader/bsdf_factory.cc
  scene/loader/texture_factory.cc
  scene/loader/scene_loader.cc
  scene/loader/builtin_scene.cc
  scene/loader/obj_reader.cc
  scene/loader/ply_reader.cc
  scene/loader/serialized_reader.cc
  scene/loader/primitives.cc
  image/adaptation.cc
  image/image_io.cc
  image/metrics.cc
  image/false_color.cc
  integrators/bdpt_weights.cc
  integrators/bidir_path_tracer.cc
  integrators/path_tracer.cc
  integrators/vpl_exhaustive.cc
  integrators/vpl_lightcuts.cc
  lightcuts/cluster_bound.cc
  lightcuts/cube_map_bound.cc
  lightcuts/lightcut_solver.cc
  lightcuts/gather_tree.cc
  lightcuts/multidim_solver.cc
  lightcuts/light_tree.cc
  vpl/vpl_pass.cc
  vpl/vpl_terms.cc
  vpl/bidir_weights.cc
  frame/vpl_frame.cc
  frame/light_data_blob.cc
  frame/scene_bundle.cc
  frame/render_settings.cc
  frame/render_frame.cc
  frame/frame_data.cc
  render/tile.cc
  render/render_image.cc
)
add_library(bdlc::renderer ALIAS bdlc_renderer)
target_include_directories(bdlc_renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bdlc_renderer
  PUBLIC bdlc_flags fmt::fmt spdlog::spdlog Imath::Imath
  PRIVATE embree TBB::tbb OpenEXR::OpenEXR yaml-cpp pugixml tinyobjloader::tinyobjloader
          ZLIB::ZLIB PkgConfig::STB OpenSSL::Crypto)
