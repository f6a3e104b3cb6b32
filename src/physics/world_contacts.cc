// The world's contact queries (MaxPenetration, LinkTouches, LinkContactForce) over the contact
// points the last step left, through the one manifold visitor (contact_visitor.h), and the parts'
// watch: each part's deepest contact point after every narrow phase, its fastest point after
// every step.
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

// One walk over every manifold: a point's depth counts for the part on either side of it.
void World::Impl::WatchContacts() {
  const double t = steps * options.step_s;  // the narrow phase sees the state at the step's start
  btDispatcher& d = *world->getDispatcher();
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    double deepest = 0.0;
    for (int c = 0; c < pm->getNumContacts(); ++c)
      deepest = std::max(deepest, -static_cast<double>(pm->getContactPoint(c).getDistance()));
    if (deepest <= 0.0) continue;
    const btCollisionObject* body[2] = {pm->getBody0(), pm->getBody1()};
    for (int k = 0; k < 2; ++k) {
      const int i = PartIndexOf(body[k]);
      if (i < 0 || deepest <= watches[i].depth) continue;
      watches[i].depth = deepest;
      watches[i].depth_t = t;
      watches[i].into = body[1 - k];
    }
  }
}

void World::Impl::WatchSpeeds() {
  const double t = steps * options.step_s;
  for (size_t i = 0; i < parts.size(); ++i) {
    const btRigidBody* b = parts[i];
    if (!b || !b->isActive()) continue;
    const double v = b->getLinearVelocity().length() +
                     b->getAngularVelocity().length() * part_reach_m[i];
    if (v <= watches[i].speed) continue;
    watches[i].speed = v;
    watches[i].speed_t = t;
  }
}

std::string World::Impl::BodyName(const btCollisionObject* o) const {
  if (!o) return "";
  if (o == table) return "table";
  if (o == box) return "box";
  if (const int i = PartIndexOf(o); i >= 0) return part_names[i];
  if (const int l = RobotLinkOf(o); l >= 0) return links.at(l).name;
  return "?";
}

PartWatch World::PartWatchOf(int part) const {
  impl_->Part(part);  // throws for an absent part
  const Impl::Watch& w = impl_->watches[part];
  return {w.speed, w.speed_t, w.depth, w.depth_t, impl_->BodyName(w.into)};
}

void World::ResetPartWatches() {
  for (auto& w : impl_->watches) w = Impl::Watch{};
}

}  // namespace kittwin::physics
