#include "foresight/param_binding.hpp"

#include <gtest/gtest.h>

#include "foresight/errors.hpp"

namespace foresight {
namespace {

enum class Mode { fast, exact };

struct Search {
  int samples = 5;
  std::size_t expansions = 20000;
};

struct Options {
  bool verbose = false;
  int steps = 10;
  std::int64_t seed_offset = -3;
  double gain = 0.5;
  float ratio = 0.25F;
  std::string label = "uav";
  std::vector<double> weights = {1.0, 2.0};
  Vec3 limits = Vec3(1.0, 2.0, 3.0);
  std::optional<Vec3> variance;
  Mode mode = Mode::exact;
  bool realtime = false;
  Search search;
  std::vector<int> parsed = {1, 2};
};

std::vector<int> parse_ints(const std::string& text) {
  std::vector<int> values;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma - start);
    if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos)
      throw ConfigurationError("parsed: '" + item + "' is not a whole number");
    values.push_back(std::stoi(item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

std::string format_ints(const std::vector<int>& values) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i)
    text += (i ? "," : "") + std::to_string(values[i]);
  return text;
}

ParamBinding<Options> binding() {
  ParamBinding<Options> p;
  p.add("verbose", &Options::verbose, "print more");
  p.add("steps", &Options::steps, "steps").at_least(1).at_most(1000);
  p.add("seed_offset", &Options::seed_offset, "added to the seed");
  p.add("gain", &Options::gain, "gain").greater_than(0.0).at_most(1.0);
  p.add("ratio", &Options::ratio, "ratio").at_least(0.0).at_most(1.0);
  p.add("label", &Options::label, "name");
  p.add("weights", &Options::weights, "weights").sizes_up_to(4).at_least(0.0).at_most(10.0);
  p.add("limits", &Options::limits, "per axis").greater_than(0.0).at_most(100.0).in("m/s");
  p.add("variance", &Options::variance, "R").at_least(0.0).at_most(1e4);
  p.add("mode", &Options::mode, {{"fast", Mode::fast}, {"exact", Mode::exact}}, "how hard");
  p.add("time_budget", &Options::realtime, {{"work", false}, {"realtime", true}}, "budget");
  p.add("samples", member(&Options::search, &Search::samples), "samples").at_least(1).at_most(50);
  p.add("max_expansions", member(&Options::search, &Search::expansions), "budget")
      .at_least(1)
      .at_most(1e6);
  p.add_parsed("parsed", &Options::parsed, parse_ints, format_ints, "comma-separated");
  return p;
}

Options read_with(const std::map<std::string, ParamValue>& given) {
  const ParamBinding<Options> p = binding();
  std::vector<ParamIssue> issues;
  const std::optional<Params> params = resolve(p.schema(), given, &issues);
  if (!params) throw std::logic_error(issues.front().message);
  return p.read(*params);
}

const ParamSpec& spec_of(const ParamSchema& schema, const std::string& name) {
  const ParamSpec* spec = schema.find(name);
  if (spec == nullptr) throw std::logic_error("no spec " + name);
  return *spec;
}

TEST(ParamBinding, TheSchemaHasEveryDeclarationInOrderWithTheMembersDefaults) {
  const ParamSchema schema = binding().schema();
  EXPECT_EQ(schema.names(),
            (std::vector<std::string>{"verbose", "steps", "seed_offset", "gain", "ratio", "label",
                                      "weights", "limits", "variance", "mode", "time_budget",
                                      "samples", "max_expansions", "parsed"}));
  EXPECT_EQ(*spec_of(schema, "verbose").default_value, ParamValue(false));
  EXPECT_EQ(*spec_of(schema, "steps").default_value, ParamValue(std::int64_t{10}));
  EXPECT_EQ(*spec_of(schema, "seed_offset").default_value, ParamValue(std::int64_t{-3}));
  EXPECT_EQ(*spec_of(schema, "gain").default_value, ParamValue(0.5));
  EXPECT_EQ(*spec_of(schema, "ratio").default_value, ParamValue(0.25));
  EXPECT_EQ(*spec_of(schema, "label").default_value, ParamValue(std::string("uav")));
  EXPECT_EQ(*spec_of(schema, "weights").default_value, ParamValue(std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(*spec_of(schema, "limits").default_value,
            ParamValue(std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(*spec_of(schema, "variance").default_value, ParamValue(std::vector<double>{}));
  EXPECT_EQ(*spec_of(schema, "mode").default_value, ParamValue(std::string("exact")));
  EXPECT_EQ(*spec_of(schema, "time_budget").default_value, ParamValue(std::string("work")));
  EXPECT_EQ(*spec_of(schema, "samples").default_value, ParamValue(std::int64_t{5}));
  EXPECT_EQ(*spec_of(schema, "max_expansions").default_value, ParamValue(std::int64_t{20000}));
  EXPECT_EQ(*spec_of(schema, "parsed").default_value, ParamValue(std::string("1,2")));
}

TEST(ParamBinding, TheMembersTypeGivesTheParameterType) {
  const ParamSchema schema = binding().schema();
  EXPECT_EQ(spec_of(schema, "verbose").type, ParamType::boolean);
  EXPECT_EQ(spec_of(schema, "steps").type, ParamType::integer);
  EXPECT_EQ(spec_of(schema, "max_expansions").type, ParamType::integer);
  EXPECT_EQ(spec_of(schema, "gain").type, ParamType::real);
  EXPECT_EQ(spec_of(schema, "ratio").type, ParamType::real);
  EXPECT_EQ(spec_of(schema, "label").type, ParamType::text);
  EXPECT_EQ(spec_of(schema, "weights").type, ParamType::real_list);
  EXPECT_EQ(spec_of(schema, "mode").type, ParamType::text);
  EXPECT_EQ(spec_of(schema, "parsed").type, ParamType::text);
}

TEST(ParamBinding, RangesUnitsChoicesAndListLengthsAreTheDeclarations) {
  const ParamSchema schema = binding().schema();
  EXPECT_EQ(spec_of(schema, "steps").allowed(), "integer in [1, 1000]");
  EXPECT_EQ(spec_of(schema, "limits").allowed(),
            "list of reals, each in (0, 100], of length 3 (m/s)");
  EXPECT_EQ(spec_of(schema, "variance").allowed(),
            "list of reals, each in [0, 10000], of length 0 or 3");
  EXPECT_EQ(spec_of(schema, "weights").allowed(),
            "list of reals, each in [0, 10], of length 0 to 4");
  EXPECT_EQ(spec_of(schema, "mode").allowed(), "string, one of: fast, exact");
  EXPECT_EQ(spec_of(schema, "time_budget").allowed(), "string, one of: work, realtime");
}

TEST(ParamBinding, ReadsEveryTypeIntoItsMember) {
  const Options o = read_with({{"verbose", true},
                               {"steps", std::int64_t{7}},
                               {"seed_offset", std::int64_t{-9000000000}},
                               {"gain", 0.75},
                               {"ratio", 0.5},
                               {"label", std::string("uav7")},
                               {"weights", std::vector<double>{3.0}},
                               {"limits", std::vector<double>{4.0, 5.0, 6.0}},
                               {"variance", std::vector<double>{0.1, 0.2, 0.3}},
                               {"mode", std::string("fast")},
                               {"time_budget", std::string("realtime")},
                               {"samples", std::int64_t{9}},
                               {"max_expansions", std::int64_t{123456}},
                               {"parsed", std::string("4,5,6")}});
  EXPECT_TRUE(o.verbose);
  EXPECT_EQ(o.steps, 7);
  EXPECT_EQ(o.seed_offset, -9000000000);
  EXPECT_EQ(o.gain, 0.75);
  EXPECT_EQ(o.ratio, 0.5F);
  EXPECT_EQ(o.label, "uav7");
  EXPECT_EQ(o.weights, std::vector<double>{3.0});
  EXPECT_EQ(o.limits, Vec3(4.0, 5.0, 6.0));
  ASSERT_TRUE(o.variance.has_value());
  EXPECT_EQ(*o.variance, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(o.mode, Mode::fast);
  EXPECT_TRUE(o.realtime);
  EXPECT_EQ(o.search.samples, 9);
  EXPECT_EQ(o.search.expansions, 123456u);
  EXPECT_EQ(o.parsed, (std::vector<int>{4, 5, 6}));
}

TEST(ParamBinding, DefaultsReadBackAsTheStructsInitialisers) {
  const Options o = read_with({});
  const Options d;
  EXPECT_EQ(o.steps, d.steps);
  EXPECT_EQ(o.gain, d.gain);
  EXPECT_EQ(o.limits, d.limits);
  EXPECT_FALSE(o.variance.has_value());
  EXPECT_EQ(o.mode, d.mode);
  EXPECT_EQ(o.search.expansions, d.search.expansions);
  EXPECT_EQ(o.parsed, d.parsed);
}

TEST(ParamBinding, BoundMembersRoundTripThroughParams) {
  const ParamBinding<Options> p = binding();
  Options o;
  o.verbose = true;
  o.steps = 999;
  o.gain = 1.0;
  o.limits = Vec3(9.0, 8.0, 7.0);
  o.variance = Vec3(1.0, 2.0, 3.0);
  o.mode = Mode::fast;
  o.realtime = true;
  o.search.samples = 50;
  o.parsed = {7};
  const Params params = p.params_of(o);
  std::map<std::string, ParamValue> given(params.values().begin(), params.values().end());
  std::vector<ParamIssue> issues;
  const std::optional<Params> resolved = resolve(p.schema(), given, &issues);
  ASSERT_TRUE(resolved) << issues.front().message;
  const Options back = p.read(*resolved);
  EXPECT_EQ(back.verbose, o.verbose);
  EXPECT_EQ(back.steps, o.steps);
  EXPECT_EQ(back.gain, o.gain);
  EXPECT_EQ(back.limits, o.limits);
  EXPECT_EQ(back.variance, o.variance);
  EXPECT_EQ(back.mode, o.mode);
  EXPECT_EQ(back.realtime, o.realtime);
  EXPECT_EQ(back.search.samples, o.search.samples);
  EXPECT_EQ(back.parsed, o.parsed);
}

TEST(ParamBinding, AParseFunctionRefusesWithAConfigurationError) {
  EXPECT_THROW(read_with({{"parsed", std::string("1,x")}}), ConfigurationError);
}

TEST(ParamBinding, ANameDeclaredTwiceIsAProgrammingError) {
  ParamBinding<Options> p;
  p.add("gain", &Options::gain, "gain");
  EXPECT_THROW(p.add("gain", &Options::ratio, "again"), std::logic_error);
}

TEST(ParamBinding, TwoNamesBoundToOneMemberAreAProgrammingError) {
  ParamBinding<Options> p;
  p.add("samples", member(&Options::search, &Search::samples), "samples");
  try {
    p.add("samples_x", member(&Options::search, &Search::samples), "samples again");
    FAIL() << "no error";
  } catch (const std::logic_error& error) {
    EXPECT_EQ(std::string(error.what()),
              "ParamBinding: 'samples_x' and 'samples' are bound to the same member");
  }
}

TEST(ParamBinding, ADefaultOutsideItsRangeOrChoicesIsAProgrammingError) {
  ParamBinding<Options> p;
  p.add("steps", &Options::steps, "steps").at_least(20);
  EXPECT_THROW(p.schema(), std::logic_error);

  Options unnamed;
  unnamed.mode = static_cast<Mode>(7);
  ParamBinding<Options> q(unnamed);
  EXPECT_THROW(q.add("mode", &Options::mode, {{"fast", Mode::fast}}, "how"), std::logic_error);
}

TEST(ParamBinding, AnIntegerRangeTheMemberCannotHoldIsAProgrammingError) {
  ParamBinding<Options> unbounded;
  unbounded.add("steps", &Options::steps, "an int with no range");
  EXPECT_THROW(unbounded.schema(), std::logic_error);

  ParamBinding<Options> negative;
  negative.add("max_expansions", member(&Options::search, &Search::expansions), "size_t")
      .at_least(-1)
      .at_most(10);
  EXPECT_THROW(negative.schema(), std::logic_error);

  ParamBinding<Options> wide;
  wide.add("seed_offset", &Options::seed_offset, "an int64 holds every integer parameter");
  EXPECT_NO_THROW(wide.schema());
}

TEST(ParamBinding, AVec3MemberKeepsItsLengthOfThree) {
  ParamBinding<Options> p;
  p.add("limits", &Options::limits, "per axis").sizes({0, 3});
  EXPECT_THROW(p.schema(), std::logic_error);
}

TEST(ParamBinding, ParamsThatSkippedValidationAreAProgrammingError) {
  const ParamBinding<Options> p = binding();
  Params params = p.params_of(Options());
  params.set("steps", std::int64_t{0});
  EXPECT_THROW(p.read(params), std::logic_error);
  Params missing;
  EXPECT_THROW(p.read(missing), std::logic_error);
}

struct Outer {
  Options inner;
  double extra = 2.0;
};

TEST(ParamBinding, IncludeTakesOverAnotherBindingsParametersWithTheOuterDefaults) {
  Outer defaults;
  defaults.inner.gain = 0.9;
  ParamBinding<Outer> outer(defaults);
  outer.include(binding(), &Outer::inner, {"gain", "mode"});
  outer.add("extra", &Outer::extra, "extra").at_least(0.0).at_most(10.0);
  const ParamSchema schema = outer.schema();
  EXPECT_EQ(schema.names(), (std::vector<std::string>{"gain", "mode", "extra"}));
  EXPECT_EQ(*spec_of(schema, "gain").default_value, ParamValue(0.9));
  EXPECT_EQ(spec_of(schema, "gain").allowed(), "real in (0, 1]");

  std::vector<ParamIssue> issues;
  const auto params = resolve(schema, {{"mode", std::string("fast")}}, &issues);
  ASSERT_TRUE(params);
  const Outer o = outer.read(*params);
  EXPECT_EQ(o.inner.gain, 0.9);
  EXPECT_EQ(o.inner.mode, Mode::fast);
  EXPECT_EQ(o.inner.steps, Options().steps) << "a parameter not taken over keeps its default";

  EXPECT_THROW(outer.include(binding(), &Outer::inner, {"no_such"}), std::logic_error);
  EXPECT_THROW(outer.include(binding(), &Outer::inner, {"steps", "gain"}), std::logic_error)
      << "gain is declared already";
}

TEST(ParamBinding, IncludingEverythingKeepsTheInnerOrder) {
  ParamBinding<Outer> outer;
  outer.include(binding(), &Outer::inner);
  EXPECT_EQ(outer.schema().names(), binding().schema().names());
}

}  // namespace
}  // namespace foresight
