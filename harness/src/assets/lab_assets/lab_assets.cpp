// The labs whose generators the tables hold.
#include "assets/lab_assets/lab_assets.hpp"

namespace shadelab::assets_detail {

void add_lab_textures(TextureTable& table) {
  add_parallax_textures(table);
  add_bidon_textures(table);
  add_caillou_textures(table);
  add_caillou_water_textures(table);
}

void add_lab_meshes(MeshTable& table) {
  add_bidon_meshes(table);
  add_caillou_meshes(table);
}

}  // namespace shadelab::assets_detail
