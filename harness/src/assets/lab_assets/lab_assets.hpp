// The bundled labs' own generators (internal to the assets module): textures and meshes that
// belong to one lab's scene, kept apart from the generic ones (quad, fullscreen, checker,
// constant, normal_from_height) in assets/. Their lab.toml names (bricks, label_decal,
// pebble_albedo, can, ...) are unchanged. A lab's new generator is a row in its file here.
#pragma once
#include "assets/mesh_builders.hpp"
#include "assets/textures_internal.hpp"

namespace shadelab::assets_detail {

// Every lab's rows, called once by the generator tables (textures.cpp, meshes.cpp).
void add_lab_textures(TextureTable& table);
void add_lab_meshes(MeshTable& table);

void add_parallax_textures(TextureTable& table);  // parallax_bricks.cpp: bricks, brick_albedo
void add_bidon_textures(TextureTable& table);     // bidon_textures.cpp: label_decal, brushed_metal, rust, blend_map
void add_bidon_meshes(MeshTable& table);          // bidon_meshes.cpp: can
void add_caillou_textures(TextureTable& table);   // caillou_textures.cpp: pebble_albedo, caustics
void add_caillou_meshes(MeshTable& table);        // caillou_meshes.cpp: ellipsoid, water_plane
void add_caillou_water_textures(TextureTable& table);  // caillou_water.cpp: water_height, river_bed

}  // namespace shadelab::assets_detail
