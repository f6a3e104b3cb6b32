#include "scene/scene.h"

#include "common/error.h"

namespace kittwin::scene {

const View* Scene::FindView(const std::string& name) const {
  for (const View& v : views)
    if (v.name == name) return &v;
  return nullptr;
}

Scene LoadScene(const std::filesystem::path& path) { return LoadScene(path, LoadOptions{}); }

Scene LoadScene(const std::filesystem::path& path, const LoadOptions&) {
  throw RuntimeFailure(path.string() + ": LoadScene is not implemented yet");
}

}  // namespace kittwin::scene
