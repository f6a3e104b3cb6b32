#include "scene/yaml_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "common/error.h"

namespace kittwin::scene {
namespace {

std::filesystem::path Write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("kittwin_yaml_reader_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReaderTest, ReadsTypedValues) {
  const auto f = Write(
      "ok.yaml",
      "a: 1.5\nn: 3\nflag: true\nname: x\nv: [1, 2, 3]\npts: [[0, 0], [1, 2]]\nsub: {k: 2}\n");
  const YamlReader r = YamlReader::Open(f);
  EXPECT_DOUBLE_EQ(r.Double("a", 0, 10), 1.5);
  EXPECT_EQ(r.Int("n", 0, 10), 3);
  EXPECT_TRUE(r.Bool("flag"));
  EXPECT_EQ(r.String("name"), "x");
  EXPECT_EQ(r.Doubles("v", 3, 0, 5), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(r.Points("pts", -5, 5).size(), 2u);
  EXPECT_EQ(r.Map("sub").Int("k", 0, 5), 2);
  EXPECT_DOUBLE_EQ(r.DoubleOr("absent", 4.0, 0, 10), 4.0);
  EXPECT_NO_THROW(r.RejectUnknown());
}

TEST(YamlReaderTest, MessagesNameFileLineKeyAndValue) {
  const auto f =
      Write("bad.yaml", "top:\n  height_mm: tall\n  count: 2.5\n  big: 900\n  list: [1, 2]\n");
  const YamlReader top = YamlReader::Open(f).Map("top");
  std::string e = ErrorOf([&] { top.Double("height_mm", 0, 100); });
  EXPECT_NE(e.find(f.string() + ":2"), std::string::npos) << e;
  EXPECT_NE(e.find("top.height_mm"), std::string::npos) << e;
  EXPECT_NE(e.find("'tall'"), std::string::npos) << e;
  e = ErrorOf([&] { top.Int("count", 0, 10); });
  EXPECT_NE(e.find("top.count: value '2.5' is not an integer"), std::string::npos) << e;
  e = ErrorOf([&] { top.Double("big", 0, 100); });
  EXPECT_NE(e.find("top.big: value '900' is outside [0, 100]"), std::string::npos) << e;
  e = ErrorOf([&] { top.Doubles("list", 3, 0, 10); });
  EXPECT_NE(e.find("has 2 entries, expected 3"), std::string::npos) << e;
  e = ErrorOf([&] { top.Double("missing_mm", 0, 1); });
  EXPECT_NE(e.find("top: required key 'missing_mm' is missing"), std::string::npos) << e;
  e = ErrorOf([&] { top.Map("height_mm"); });
  EXPECT_NE(e.find("expected a map"), std::string::npos) << e;
}

TEST(YamlReaderTest, RejectsUnknownKeysAndHintsMisspellings) {
  const auto f = Write("unknown.yaml", "a: 1\nheigth_mm: 3\n");
  const YamlReader r = YamlReader::Open(f);
  r.Double("a", 0, 2);
  std::string e = ErrorOf([&] { r.RejectUnknown(); });
  EXPECT_NE(e.find(f.string() + ":2: heigth_mm: unknown key (value '3')"), std::string::npos) << e;
  const YamlReader r2 = YamlReader::Open(f);
  e = ErrorOf([&] { r2.Double("height_mm", 0, 10); });
  EXPECT_NE(e.find("required key 'height_mm' is missing (found unknown key 'heigth_mm'"),
            std::string::npos)
      << e;
}

TEST(YamlReaderTest, MalformedAndMissingFiles) {
  const auto f = Write("malformed.yaml", "a: [1, 2\nb: 3\n");
  std::string e = ErrorOf([&] { YamlReader::Open(f); });
  EXPECT_NE(e.find(f.string()), std::string::npos) << e;
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
  e = ErrorOf([&] { YamlReader::Open("/nonexistent/scene.yaml"); });
  EXPECT_NE(e.find("/nonexistent/scene.yaml: file not found"), std::string::npos) << e;
  const auto list = Write("list.yaml", "- 1\n- 2\n");
  EXPECT_THROW(YamlReader::Open(list), InputError);
}

TEST(YamlReaderTest, PathsResolveAgainstTheFilesDirectory) {
  const auto f = Write("paths.yaml", "mesh: sub/part.stl\nmissing: nothere.stl\n");
  const YamlReader r = YamlReader::Open(f);
  EXPECT_EQ(r.PathValue("mesh"), f.parent_path() / "sub/part.stl");
  const std::string e = ErrorOf([&] { r.ExistingFile("missing"); });
  EXPECT_NE(e.find("missing: value 'nothere.stl' names a file that does not exist"),
            std::string::npos)
      << e;
}

TEST(YamlReaderTest, FlattensSectionsToDottedKeysWithLines) {
  const auto f =
      Write("flat.yaml",
            "vision:\n  near_cut_m: 0.55\n  arm:\n    host: 10.0.0.2\n  xs: [0.1, 0.2, 0.3]\n");
  const YamlReader r = YamlReader::Open(f);
  ParamSet p("flat: vision");
  FlattenInto(r.Map("vision"), p);
  EXPECT_EQ(p.values().at("near_cut_m"), "0.55");
  EXPECT_EQ(p.values().at("arm.host"), "10.0.0.2");
  EXPECT_EQ(p.values().at("xs"), "0.1,0.2,0.3");
  // The location is kept for messages.
  p.Double("near_cut_m", 0.5, 0, 1);
  const std::string e = ErrorOf([&] { p.Double("xs", 0, 0, 1); });  // a list is no number
  EXPECT_NE(e.find("line 5"), std::string::npos) << e;
  EXPECT_NE(e.find("'xs'"), std::string::npos) << e;
}

}  // namespace
}  // namespace kittwin::scene
