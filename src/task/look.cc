#include "task/look.h"

namespace kittwin::task {

namespace {
// A free-text value (ParamSet has typed reads only: the value itself is the one allowed choice).
std::string Text(const ParamSet& p, const std::string& key, const std::string& fallback) {
  if (!p.Has(key)) return p.Choice(key, fallback, {fallback});
  return p.Choice(key, fallback, {p.values().at(key)});
}
}  // namespace

LookParams LookParams::Read(const ParamSet& p, bool improved) {
  LookParams s;
  if (improved) {
    s.robust_icp = true;
    s.max_relooks = 2;
  }
  s.robust_icp = p.Bool("robust_icp", s.robust_icp);
  s.max_relooks = p.Int("max_relooks", s.max_relooks, 0, 2);
  s.close_look_height_m = p.Double("close_look_height_m", s.close_look_height_m, 0.2, 2.0);
  s.overview_height_m = p.Double("overview_height_m", s.overview_height_m, 0.2, 3.0);
  s.search_radius_m = p.Double("search_radius_m", s.search_radius_m, 0.001, 0.5);
  s.parts_view = Text(p, "parts_view", s.parts_view);
  s.box_view = Text(p, "box_view", s.box_view);
  return s;
}

}  // namespace kittwin::task
