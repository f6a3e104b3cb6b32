#include "scene/kitting_box.h"

#include "common/error.h"

namespace kittwin::scene {

BoxSpec MakeKittingBox(const std::vector<PartSpec>&, const BoxOptions&) {
  throw RuntimeFailure("MakeKittingBox is not implemented yet");
}

}  // namespace kittwin::scene
