// The harness's one strict YAML reader: what it rejects, and what its errors say.
#include "sim/common/strict_yaml.hpp"

#include <catch2/catch.hpp>
#include <functional>

namespace vireloc::sim {
namespace {

std::string ErrorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const YamlError& error) {
    return error.what();
  }
  return "";
}

StrictYaml Root(const std::string& text) {
  return StrictYaml(ParseYamlDocument(text, "t.yaml"), "t.yaml", "");
}

}  // namespace

TEST_CASE("typed values are read with their ranges and defaults", "[strict_yaml]") {
  StrictYaml root =
      Root("speed_mps: 0.5\ncount: 3\non: true\nname: office\nxyz: [1, 2, 3]\nsub: {a: 1}\n");
  CHECK(root.Number("speed_mps", 0.0, 5.0) == 0.5);
  CHECK(root.Integer("count", 1, 10) == 3);
  CHECK(root.Flag("on"));
  CHECK(root.Text("name") == "office");
  CHECK(root.Vector3("xyz") == Eigen::Vector3d(1, 2, 3));
  CHECK(root.NumberOr("absent", 7.0) == 7.0);
  CHECK(root.Choice("mode", "fast", {"fast", "slow"}) == "fast");
  StrictYaml sub = root.Child("sub");
  CHECK(sub.Integer("a") == 1);
  CHECK(sub.KeyPath("a") == "sub.a");
  sub.Finish();
  root.Finish();
}

TEST_CASE("errors name the file, the key, the value, the rule and the line", "[strict_yaml]") {
  StrictYaml root = Root("speed_mps: -1\nmode: turbo\n");
  CHECK(ErrorOf([&] { root.Number("speed_mps", 0.0, 5.0); }) ==
        "t.yaml: speed_mps = -1: must be in [0, 5] (line 1)");
  CHECK(ErrorOf([&] {
          root.Choice("mode", "", {"fast", "slow"});
        }) == "t.yaml: mode = turbo: must be one of: fast, slow (line 2)");
  CHECK_THAT(ErrorOf([&] { root.Text("name"); }),
             Catch::Contains("t.yaml: name = (missing): is required"));
}

TEST_CASE("strict means strict: unknown and repeated keys, quoted numbers, several documents",
          "[strict_yaml]") {
  StrictYaml typo = Root("sped_mps: 1\n");
  CHECK_THAT(ErrorOf([&] { typo.Finish(); }), Catch::Contains("sped_mps = 1: unknown key"));
  CHECK_THAT(ErrorOf([&] { typo.AllowOnly({"speed_mps"}); }),
             Catch::Contains("allowed here: speed_mps"));
  CHECK_THAT(ErrorOf([] { Root("a: 1\nb: 2\na: 3\n"); }),
             Catch::Contains("t.yaml: a: the key appears twice (line 3)"));
  StrictYaml quoted = Root("count: \"3\"\nspeed: '0.5'\n");
  CHECK_THAT(ErrorOf([&] { quoted.Integer("count"); }),
             Catch::Contains("count = 3: must be an integer"));
  CHECK_THAT(ErrorOf([&] { quoted.Number("speed"); }), Catch::Contains("written without quotes"));
  CHECK(quoted.Text("count") == "3");  // as text it is fine
  CHECK_THAT(ErrorOf([] { ParseYamlDocument("a: 1\n---\nb: 2\n", "t.yaml"); }),
             Catch::Contains("2 YAML documents"));
  CHECK_THAT(ErrorOf([] { ParseYamlDocument("a: [1, 2\n", "t.yaml"); }),
             Catch::Contains("t.yaml: not valid YAML"));
  // yaml-cpp alone runs out of memory on this (tests/data/fuzz/scenario/ has the input the
  // fuzzer found); the syntax pass refuses it with its line.
  CHECK_THAT(ErrorOf([] { ParseYamlDocument("   [1, 2], [3, 4]\n", "t.yaml"); }),
             Catch::Contains("t.yaml: not valid YAML: syntax error at line 1"));
  // yaml-cpp 0.7 loops forever on this valid YAML (a tagged top-level scalar continued
  // on a line starting with a comma; found by the scenario fuzz target).
  CHECK_THAT(ErrorOf([] { ParseYamlDocument("! F\n,2[ m\" 0]", "t.yaml"); }),
             Catch::Contains("t.yaml: not valid YAML: syntax error at line 1: the document must be "
                             "a mapping of keys to values"));
  CHECK_THAT(ErrorOf([] { ParseYamlDocument("- a\n- b\n", "t.yaml"); }),
             Catch::Contains("must be a mapping of keys to values"));
  CHECK_THAT(ErrorOf([] { ParseYamlDocument("", "t.yaml"); }),
             Catch::Contains("t.yaml: the file is empty"));
  CHECK_THAT(ErrorOf([] { Root("- a\n- b\n"); }), Catch::Contains("must be a mapping"));
}

}  // namespace vireloc::sim
