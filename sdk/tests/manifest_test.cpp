#include "foresight/manifest.hpp"

#include <gtest/gtest.h>

namespace foresight {
namespace {

class ExamplePredictor : public Predictor {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  std::unique_ptr<TrackFilter> create_filter(const Measurement&) override { return nullptr; }
};

class ExampleOutput : public Output {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
};

TEST(Manifest, EntriesCarryKindFromTheBaseClass) {
  const PluginEntry predictor = FORESIGHT_PLUGIN(ExamplePredictor, "example", "1.0.0", "doc");
  const PluginEntry output = FORESIGHT_PLUGIN(ExampleOutput, "example_out", "1.0.0", "doc");
  EXPECT_EQ(predictor.kind, PluginKind::predictor);
  EXPECT_EQ(output.kind, PluginKind::output);
  std::unique_ptr<Plugin> made(predictor.create());
  EXPECT_EQ(made->kind(), PluginKind::predictor);
}

TEST(Manifest, TypeNamesMatchTheSizeFields) {
  EXPECT_EQ(sizeof(SdkTypeSizes) / sizeof(std::uint32_t), std::size(kSdkTypeNames));
}

TEST(Manifest, LeadsWithAbiVersionAndSize) {
  const PluginEntry entries[] = {FORESIGHT_PLUGIN(ExamplePredictor, "example", "1.0.0", "doc")};
  const Manifest manifest = detail::make_manifest(entries, 1);
  EXPECT_EQ(offsetof(Manifest, abi_version), 0u);
  EXPECT_EQ(offsetof(Manifest, manifest_size), 4u);
  EXPECT_EQ(manifest.abi_version, kAbiVersion);
  EXPECT_EQ(manifest.manifest_size, sizeof(Manifest));
}

}  // namespace
}  // namespace foresight
