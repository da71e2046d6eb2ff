// Schemas, nearest-name suggestions and initial-field expressions.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support.hpp"
#include "tsuchi/expression.hpp"
#include "tsuchi/scenario_schema.hpp"
#include "tsuchi/schema.hpp"

namespace {

using namespace tsuchi;

TEST(Schema, NearestName) {
  EXPECT_EQ(edit_distance("linear_elastc", "linear_elastic"), 1u);
  EXPECT_EQ(nearest_name("linear_elastc", {"drucker_prager", "linear_elastic"}), "linear_elastic");
  EXPECT_EQ(nearest_name("zzz", {"drucker_prager", "linear_elastic"}), "");
}

// A parameter declared once: the builder's handle names it, carries its type, and reads the
// value (default included) as the name does; a handle of another type is a plugin bug, refused
// where it is made.
TEST(Schema, HandlesReadWhatTheirDeclarationNamed) {
  Schema s;
  const Parameter<double> modulus = s.real("youngs_modulus", "Pa", "E").above(0.0);
  const Parameter<long> steps = s.integer("steps", "n").fallback(4L);
  const Parameter<std::string> cone = s.string("cone", "which").one_of({"a", "b"});
  const Parameter<std::vector<double>> props = s.real_list("props", "", "p").optional();
  EXPECT_EQ(modulus.name, "youngs_modulus");
  ParameterSet p;
  p.set("youngs_modulus", 2.5e7, {});
  p.set("steps", *s.find("steps")->default_value, {});
  p.set("cone", std::string("b"), {});
  EXPECT_EQ(p[modulus], 2.5e7);
  EXPECT_EQ(p[steps], 4L);
  EXPECT_EQ(p[cone], "b");
  EXPECT_FALSE(p.has(props));
  EXPECT_THROW(p[props], InputError);  // optional and not given: as by name
  try {
    p.fail(modulus, "is too large");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'youngs_modulus' is too large"),
              std::string::npos);
  }
  EXPECT_THROW(Parameter<long> wrong = s.real("friction_angle", "deg", "phi"), std::logic_error);
}

TEST(Schema, JsonListsEveryField) {
  Schema s;
  s.real("youngs_modulus", "Pa", "Young's modulus").above(0.0);
  s.string("variant", "which").one_of({"a", "b"}).fallback(std::string("a"));
  const std::string json = schema_to_json(s, 0);
  EXPECT_NE(json.find("\"name\": \"youngs_modulus\""), std::string::npos);
  EXPECT_NE(json.find("\"unit\": \"Pa\""), std::string::npos);
  EXPECT_NE(json.find("\"min\": 0"), std::string::npos);
  EXPECT_NE(json.find("\"min_inclusive\": false"), std::string::npos);
  EXPECT_NE(json.find("\"choices\": [\"a\", \"b\"]"), std::string::npos);
  EXPECT_NE(json.find("\"default\": \"a\""), std::string::npos);
  EXPECT_NE(json.find("\"required\": true"), std::string::npos);
}

TEST(Expression, EvaluatesAndReportsErrors) {
  const Expression e = Expression::parse("0.1 * sin(pi * x / 50) + 2^3 - -y + z/4");
  EXPECT_NEAR(e(25.0, 1.0, 2.0), 0.1 + 8.0 + 1.0 + 0.5, 1e-14);
  EXPECT_NEAR(Expression::parse("sqrt(abs(-16)) * exp(0) + cos(0) - log(1)")(0, 0, 0), 5.0, 1e-14);
  try {
    Expression::parse("0.1 * sinn(x)");
    FAIL() << "an unknown function must be an error";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("unknown name 'sinn'"), std::string::npos);
    EXPECT_NE(std::string(err.what()).find("character 7"), std::string::npos);
  }
  EXPECT_THROW(Expression::parse("(1 + 2"), std::invalid_argument);
  EXPECT_THROW(Expression::parse("1 +"), std::invalid_argument);
}

// Issue 17: a flat sum of 101 terms was "nested too deeply" (the depth counted every term);
// the depth is how deeply the parser is nested now, bounded for parentheses, signs and powers.
TEST(Expression, DepthIsNestingNotLength) {
  std::string flat = "x";
  for (int k = 0; k < 200; ++k) flat += " + 1";
  EXPECT_DOUBLE_EQ(Expression::parse(flat)(0.5, 0, 0), 200.5);
  const std::string nested = std::string(150, '(') + "x" + std::string(150, ')');
  for (const std::string& deep : {nested, std::string(150, '-') + "x"}) {
    try {
      Expression::parse(deep);
      ADD_FAILURE() << "no error for " << deep;
    } catch (const std::invalid_argument& err) {
      const std::string m = err.what();
      EXPECT_NE(m.find("nested more than 100 deep"), std::string::npos) << m;
      EXPECT_LT(m.size(), 200u) << m;  // the expression is not echoed whole
    }
  }
  EXPECT_DOUBLE_EQ(Expression::parse(std::string(90, '(') + "x" + std::string(90, ')'))(2, 0, 0),
                   2.0);
}

}  // namespace

// Issue 20, part 3: the scenario reference's tables of the core's blocks are the schema the
// reader checks against: each block's generated region equals scenario_block_markdown, and
// every region names a block that exists.
TEST(ScenarioSchema, TheReferenceTablesAreTheSchema) {
  std::ifstream in(test::source_path("docs/scenario-reference.md"));
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::vector<std::string> paths = scenario_block_paths();
  EXPECT_GE(paths.size(), 15u);
  for (const std::string& path : paths) {
    const std::string command = "tsuchi schema --markdown" + (path.empty() ? "" : " " + path);
    const std::string begin = "<!-- generated by " + command + ": begin -->\n";
    const std::string end = "<!-- generated by " + command + ": end -->";
    const auto a = doc.find(begin), b = doc.find(end);
    ASSERT_NE(a, std::string::npos)
        << "docs/scenario-reference.md has no region for '" << path << "'";
    ASSERT_NE(b, std::string::npos) << path;
    EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), scenario_block_markdown(path))
        << "regenerate it: build/bin/" << command;
  }
  std::size_t regions = 0;
  for (std::size_t k = 0;
       (k = doc.find("<!-- generated by tsuchi schema --markdown", k)) != std::string::npos; ++k)
    ++regions;
  EXPECT_EQ(regions, 2 * paths.size()) << "a region names a block the schema has not";
}
