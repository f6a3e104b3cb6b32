#include "hw/gripper.h"

namespace kittwin::hw {

bool GripperStatus::InContact() const {
  for (int i = 0; i < 3; ++i)
    if (gDT[i] == 2) return true;
  return false;
}

}  // namespace kittwin::hw
