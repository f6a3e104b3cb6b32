#include "scene/parts.h"

#include "common/error.h"

namespace kittwin::scene {
}  // namespace kittwin::scene
