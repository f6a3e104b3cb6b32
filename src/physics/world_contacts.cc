// The world's contact queries (MaxPenetration, LinkTouches, LinkContactForce) over the contact
// points the last step left, through the one manifold visitor (contact_visitor.h).
#include "physics/contact_visitor.h"
#include "physics/world_impl.h"

namespace kittwin::physics {

double World::MaxPenetration(int part) const {
  double deepest = 0.0;
  const btCollisionObject* target = part >= 0 ? impl_->Part(part) : nullptr;
  VisitContacts(*impl_->world->getDispatcher(), target,
                [&](const btCollisionObject*, const btManifoldPoint& p) {
                  deepest = std::max(deepest, -static_cast<double>(p.getDistance()));
                  return true;
                });
  return deepest;
}

bool World::LinkTouches(int link, int part, double distance_m) const {
  const Impl& I = *impl_;
  const btCollisionObject* col = I.links.at(link).collider;
  if (!col) return false;
  bool touches = false;
  VisitContacts(*I.world->getDispatcher(), col,
                [&](const btCollisionObject* other, const btManifoldPoint& p) {
                  if (I.RobotLinkOf(other) >= 0) return true;
                  if (part >= 0 && other->getUserIndex() != part) return true;
                  if (part == -1 && other->getUserIndex() < 0) return true;
                  touches = p.getDistance() <= distance_m;
                  return !touches;
                });
  return touches;
}

double World::LinkContactForce(int link) const {
  const Impl& I = *impl_;
  const btCollisionObject* col = I.links.at(link).collider;
  if (!col) return 0.0;
  double impulse = 0.0;
  VisitContacts(*I.world->getDispatcher(), col,
                [&](const btCollisionObject* other, const btManifoldPoint& p) {
                  if (I.RobotLinkOf(other) < 0) impulse += p.getAppliedImpulse();
                  return true;
                });
  return impulse / I.options.step_s;
}

}  // namespace kittwin::physics
