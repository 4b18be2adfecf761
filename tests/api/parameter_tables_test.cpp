// Every object kind's parameter table, as ltnGetObjectParameterInfo reports
// it: each parameter named in lantern.h where its kind is documented, each
// default inside its own range, and each value checked when it is set.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_scenes.h"

using test::take_error;

namespace {

const char* const kKinds[] = {"renderer", "material", "mesh", "light", "camera", "scene"};

std::vector<LTNParameterInfo> table(const char* kind) {
  std::vector<LTNParameterInfo> rows;
  LTNParameterInfo info;
  for (int i = 0; ltnGetObjectParameterInfo(kind, i, &info); ++i) rows.push_back(info);
  return rows;
}

// lantern.h's comment just above `ltnNew<Kind>`, where the kind's parameters are listed.
std::string header_doc_of(const std::string& header, const std::string& kind) {
  std::string fn = "ltnNew" + kind;
  fn[6] = char(std::toupper(fn[6]));
  size_t at = header.find(fn + "(");
  size_t start = header.rfind("/*", at);
  return at == std::string::npos || start == std::string::npos ? "" : header.substr(start, at - start);
}

bool inside(const LTNParameterInfo& p, double x) { return x >= p.min && x <= p.max; }

}  // namespace

TEST(ParameterTables, EveryKindIsEnumeratedAndNamedInTheHeader) {
  std::ifstream f(LANTERN_HEADER);
  std::stringstream all;
  all << f.rdbuf();
  const std::string header = all.str();
  ASSERT_GT(header.size(), 1000u) << LANTERN_HEADER;
  for (const char* kind : kKinds) {
    std::vector<LTNParameterInfo> rows = table(kind);
    EXPECT_GT(rows.size(), 0u) << kind;
    EXPECT_EQ(take_error(), "") << kind;
    const std::string doc = std::string(kind) == "renderer" ? "" : header_doc_of(header, kind);
    for (const LTNParameterInfo& p : rows) {
      EXPECT_TRUE(*p.description) << kind << " " << p.name << " has no description";
      if (std::string(kind) != "renderer") {  // the renderer's are in README.md (readme_parameters)
        EXPECT_NE(doc.find(p.name), std::string::npos) << kind << " parameter " << p.name << " is not in lantern.h's ltnNew comment";
      }
    }
  }
  LTNParameterInfo info;
  EXPECT_EQ(ltnGetObjectParameterInfo("velvet", 0, &info), 0);
  EXPECT_NE(take_error().find("unknown object kind 'velvet'"), std::string::npos);
  EXPECT_EQ(ltnGetObjectParameterInfo("light", 1000, &info), 0);
  EXPECT_EQ(take_error(), "") << "past the end is not an error";
}

// The header lists every statistic ltnGetStatisticInfo enumerates, in the
// comment above ltnGetStatisticInfo.
TEST(ParameterTables, EveryStatisticIsNamedInTheHeader) {
  std::ifstream f(LANTERN_HEADER);
  std::stringstream all;
  all << f.rdbuf();
  const std::string header = all.str();
  const size_t at = header.find("typedef struct LTNStatisticInfo");
  ASSERT_NE(at, std::string::npos);
  const std::string doc = header.substr(header.rfind("/*", at), at - header.rfind("/*", at));
  const std::vector<LTNStatisticInfo> stats = lantern_api::statistic_info();
  ASSERT_GT(stats.size(), 20u);
  for (const LTNStatisticInfo& s : stats) {
    const std::string name = s.name;
    bool named = false;  // as a whole word: "samples" is not found inside "invalid_samples"
    for (size_t k = doc.find(name); k != std::string::npos && !named; k = doc.find(name, k + 1))
      named = (k == 0 || !(std::isalnum(uint8_t(doc[k - 1])) || doc[k - 1] == '_')) &&
              (k + name.size() >= doc.size() || !(std::isalnum(uint8_t(doc[k + name.size()])) || doc[k + name.size()] == '_'));
    EXPECT_TRUE(named) << "statistic " << name << " is not named in lantern.h";
  }
}

TEST(ParameterTables, DefaultsLieInTheirOwnRanges) {
  for (const char* kind : kKinds)
    for (const LTNParameterInfo& p : table(kind)) {
      if (p.type == LTN_TYPE_STRING) {
        if (*p.choices) {
          EXPECT_NE(("|" + std::string(p.choices) + "|").find("|" + std::string(p.default_value) + "|"), std::string::npos) << p.name;
        }
        continue;
      }
      if (std::string(p.default_value) == "identity") continue;
      std::istringstream in(p.default_value);
      int n = 0;
      for (double x; in >> x; ++n) EXPECT_TRUE(inside(p, x)) << kind << " " << p.name << " default " << p.default_value;
      EXPECT_EQ(n, p.type == LTN_TYPE_FLOAT3 ? 3 : 1) << kind << " " << p.name << " default '" << p.default_value << "'";
    }
}

// For every number with a bound: a value past it is refused at the set, the
// object keeps its value, and commits.
TEST(ParameterTables, ValuesAreCheckedWhenSet) {
  LTNDevice d = ltnNewDevice();
  struct Kind {
    const char* name;
    LTNObject object;
  } kinds[] = {{"material", ltnNewMaterial(d, "principled")}, {"light", ltnNewLight(d, "spot")},
               {"camera", ltnNewCamera(d, "perspective")}, {"mesh", ltnNewMesh(d)}};
  int checked = 0;
  for (const Kind& k : kinds) {
    for (const LTNParameterInfo& p : table(k.name)) {
      if (p.type != LTN_TYPE_FLOAT && p.type != LTN_TYPE_FLOAT3 && p.type != LTN_TYPE_INT) continue;
      for (double bad : {p.min - 1, p.max * 2}) {
        if (inside(p, bad) || std::abs(bad) > 1e30) continue;
        LTNError e = p.type == LTN_TYPE_FLOAT3 ? ltnSetFloat3(k.object, p.name, float(bad), 0.5f, 0.5f)
                     : p.type == LTN_TYPE_INT  ? ltnSetInt(k.object, p.name, int64_t(bad))
                                               : ltnSetFloat(k.object, p.name, bad);
        EXPECT_EQ(e, LTN_ERROR_INVALID_ARGUMENT) << k.name << " " << p.name << " = " << bad;
        EXPECT_NE(take_error().find(p.name), std::string::npos);
        ++checked;
      }
    }
    LTNParameterInfo first;
    ASSERT_TRUE(ltnGetObjectParameterInfo(k.name, 0, &first));
  }
  EXPECT_GE(checked, 20);
  EXPECT_EQ(ltnSetString(kinds[0].object, "alpha_mode", "clip"), LTN_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(take_error().find("not one of opaque|mask|blend"), std::string::npos);
  EXPECT_EQ(ltnSetFloat(kinds[1].object, "spot_size", 0), LTN_ERROR_INVALID_ARGUMENT) << "open bound";
  EXPECT_NE(take_error().find("is outside (0, 3.14159"), std::string::npos);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ltnCommit(kinds[i].object), LTN_ERROR_NONE) << kinds[i].name << " kept its good values: " << take_error();
  for (const Kind& k : kinds) ltnRelease(k.object);
  ltnRelease(d);
}
