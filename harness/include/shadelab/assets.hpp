// Generated assets: textures and meshes produced by code, deterministically, cached by content hash.
#pragma once
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "shadelab/image.hpp"
#include "shadelab/mesh.hpp"

namespace shadelab {

// What a texture generator knows: its parameters with defaults (unknown keys are input errors),
// its channel count, its layer count (1 = 2D texture, >1 = texture array) and whether it is colour.
struct TextureGeneratorInfo {
  std::string name;
  nlohmann::json defaults;   // object: parameter name → default value
  int channels = 4;
  int layers = 1;
  bool srgb = false;         // colour data (albedo) vs linear data (height, normals, masks)
  std::string description;   // one line for `shadelab list` and the report
};

// A request: the generator, its parameters (merged over defaults), the size and which layers.
struct TextureRequest {
  std::string generator;
  nlohmann::json params = nlohmann::json::object();
  int size = 256;              // width = height
  std::vector<int> layers;     // layers to produce; empty = all of them
};

// Texel data, layer-major; a layer not requested is left at 0 (and listed in `present` as false).
struct TextureData {
  int width = 0, height = 0, channels = 4, layers = 1;
  bool srgb = false;
  std::vector<float> texels;   // layers * height * width * channels, linear values in [0,1]
  std::vector<bool> present;   // per layer: generated or not
  // One layer as an image. Rows are in GL upload order: row j holds v = (j + 0.5) / height.
  Image layer(int index) const;
};

// The registry of texture generators by name.
const std::map<std::string, TextureGeneratorInfo>& texture_generators();
// Generates texels; deterministic for equal requests. Throws InputError for an unknown generator
// or parameter (naming the known ones).
TextureData generate_texture(const TextureRequest& request);
// Stable content hash of a request (generator version included) for the cache key.
std::string texture_request_hash(const TextureRequest& request);
// generate_texture through an on-disk cache under `cache_dir` (created if missing).
TextureData cached_texture(const TextureRequest& request, const std::filesystem::path& cache_dir);

// What a mesh generator knows: parameters with defaults, and a version bumped when its output
// changes (reference renders are cached by the lab's files, which name the generator, not its code).
struct MeshGeneratorInfo {
  std::string name;
  nlohmann::json defaults;
  std::string description;
  int version = 1;
};
const std::map<std::string, MeshGeneratorInfo>& mesh_generators();
// Generates a mesh ("quad", "fullscreen", "can", "ellipsoid", "water_plane"); throws InputError.
Mesh generate_mesh(const std::string& generator, const nlohmann::json& params);
// Loads a Wavefront OBJ (positions, normals, uvs; tangents computed). Throws InputError.
Mesh load_obj(const std::filesystem::path& path);
// Per-vertex tangents by Lengyel's method with Gram–Schmidt and handedness in w; degenerate
// uv triangles (r = 0) contribute nothing.
void compute_tangents(Mesh& mesh);

}  // namespace shadelab
