#include "hw/gripper.h"

namespace kittwin::hw {

bool GripperStatus::InContact() const { return FingersInContact() > 0; }

int GripperStatus::FingersInContact() const {
  int n = 0;
  for (int i = 0; i < 3; ++i) n += gDT[i] == 2 ? 1 : 0;
  return n;
}

}  // namespace kittwin::hw
