// kittwin parts: generate a part set of a family (bench/part_generator.h), or check a set with the
// generator's rules for a cell. Exit codes: 0 done (check: every part passes), 2 bad input or a
// refused part (check), 1 another failure.
#include <cstdio>
#include <memory>
#include <string>

#include "app/command.h"
#include "bench/bench_cli.h"
#include "bench/part_generator.h"
#include "common/error.h"
#include "scene/parts.h"
#include "scene/scene.h"

namespace kittwin::app {
namespace {

struct PartsArgs {
  std::string scene = "scenes/paper_cell.yaml";
  std::string strategy = "improved";
  std::string family, seed = "0", out, meshes, file;
  int count = 0;
};

void PrintLimits(const bench::PartLimits& l) {
  std::fprintf(stderr,
               "rules: across the principal axis + %.1f mm <= the hand's opening %.1f mm; smallest "
               "feature >= %.0f px at the close look %.0f mm over the table (%.2f mm for a 15 mm "
               "high part); a pocket from the box generator\n",
               l.hand_margin_m * 1000, l.hand_opening_m * 1000, l.min_feature_px,
               l.close_look_height_m * 1000, l.MinFeature_m(0.015) * 1000);
}

int Generate(const PartsArgs& a) {
  bench::PartGenRequest r;
  r.family = a.family;
  r.count = a.count;
  r.seed = bench::ParseSeed(a.seed);
  const bench::PartLimits limits = bench::LimitsFromScene(scene::LoadScene(a.scene), a.strategy);
  PrintLimits(limits);
  const bench::GeneratedSet set = bench::GeneratePartSet(r, limits);
  for (const bench::PartRefusal& f : set.refusals)
    std::fprintf(stderr, "refused a draw of %s (%s): %s\n", f.name.c_str(), f.family.c_str(),
                 f.reason.c_str());
  bench::WritePartSetFile(set, a.out);
  if (!a.meshes.empty()) bench::WritePartMeshes(set, a.meshes);
  std::printf("wrote %zu parts to %s (%zu draws refused)%s%s\n", set.parts.size(), a.out.c_str(),
              set.refusals.size(), a.meshes.empty() ? "" : ", meshes in ", a.meshes.c_str());
  return 0;
}

int Check(const PartsArgs& a) {
  const std::vector<scene::PartSpec> parts = scene::LoadPartSet(a.file);
  const bench::PartLimits limits = bench::LimitsFromScene(scene::LoadScene(a.scene), a.strategy);
  PrintLimits(limits);
  std::vector<bench::PartRefusal> refused = bench::CheckPartSet(parts, limits);
  try {  // the scene's own checks with this set: its box in box_area, each part in parts_area
    scene::LoadOptions lo;
    lo.part_set = a.file;
    scene::LoadScene(a.scene, lo);
  } catch (const InputError& e) {
    refused.push_back({"(the set)", "", std::string("in the cell of ") + a.scene + ": " + e.what()});
  }
  for (const bench::PartRefusal& f : refused)
    std::printf("refused %s: %s\n", f.name.c_str(), f.reason.c_str());
  std::printf("%s: %zu parts, %zu refused\n", a.file.c_str(), parts.size(), refused.size());
  return refused.empty() ? 0 : 2;
}

RunFn SetupParts(CLI::App& app) {
  auto a = std::make_shared<PartsArgs>();
  app.require_subcommand(1);
  CLI::App* gen = app.add_subcommand("generate", "Write a generated part set (YAML)");
  gen->add_option("--family", a->family, "A family or 'mixed' (docs/benchmark.md)")->required();
  gen->add_option("--count", a->count, "Parts in the set")->required();
  gen->add_option("--seed", a->seed, "Seed (the same arguments give the same file)");
  gen->add_option("--out", a->out, "Part-set file to write")->required();
  gen->add_option("--meshes", a->meshes, "Also write each part's mesh as DIR/<name>.stl (mm)");
  CLI::App* check = app.add_subcommand("check", "Check a part set with the generator's rules");
  check->add_option("file", a->file, "Part-set file (YAML)")->required();
  for (CLI::App* sub : {gen, check}) {
    sub->add_option("--scene", a->scene, "The cell the rules are for (default: " + a->scene + ")");
    sub->add_option("--strategy", a->strategy, "Whose open hand and close look (default improved)")
        ->check(CLI::IsMember({"paper", "improved"}));
  }
  return [a, gen] { return gen->parsed() ? Generate(*a) : Check(*a); };
}

}  // namespace

KITTWIN_COMMAND(parts, "parts", "Generate part sets of a family, or check a part set", SetupParts);

}  // namespace kittwin::app
