// The plugin loader's failure cases: each ends in a clear message, never a crash.
#include <dlfcn.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>

#include "foresight/planner.hpp"
#include "foresight/predictor.hpp"
#include "foresight/version.hpp"
#include "loader/boundary.hpp"
#include "loader/crash_guard.hpp"
#include "loader/plugin_registry.hpp"

namespace foresight {
namespace {

using ::testing::HasSubstr;

const std::string kFixtures = FORESIGHT_LOADER_FIXTURES;

std::string fixture(const std::string& directory, const std::string& library) {
  return kFixtures + "/" + directory + "/lib" + library + ".so";
}

std::string load_error_of(const std::string& path) {
  PluginRegistry registry;
  try {
    registry.load_library(path);
  } catch (const LoadError& error) {
    return error.what();
  }
  return "<no error>";
}

bool library_is_mapped(const std::string& path) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (handle == nullptr) return false;
  dlclose(handle);
  return true;
}

TEST(Loader, LoadsAGoodLibraryAndListsItsPlugins) {
  PluginRegistry registry;
  registry.scan({kFixtures + "/good"});
  EXPECT_TRUE(registry.problems().empty());
  ASSERT_EQ(registry.plugins().size(), 2u);
  const PluginInfo* info = registry.find("fixture_predictor");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->kind, PluginKind::predictor);
  EXPECT_EQ(info->version, "1.2.3");
  EXPECT_THAT(info->library, HasSubstr("libgood.so"));
  auto predictor = registry.create_as<Predictor>("fixture_predictor");
  ASSERT_NE(predictor, nullptr);
  EXPECT_EQ(predictor->parameters().specs().front().name, "gain");
}

TEST(Loader, MissingFile) {
  EXPECT_THAT(load_error_of(kFixtures + "/nowhere/libabsent.so"), HasSubstr("no such file"));
}

TEST(Loader, FileThatIsNotASharedLibrary) {
  const std::string message = load_error_of(kFixtures + "/broken/libnot_elf.so");
  EXPECT_THAT(message, HasSubstr("cannot be loaded"));
  EXPECT_THAT(message, HasSubstr("libnot_elf.so"));
}

TEST(Loader, LibraryThatIsNotAPlugin) {
  const std::string message = load_error_of(fixture("broken", "not_a_plugin"));
  EXPECT_THAT(message, HasSubstr("not a Foresight plugin"));
  EXPECT_THAT(message, HasSubstr("foresight_plugin_manifest"));
}

TEST(Loader, WrongAbiVersion) {
  const std::string message = load_error_of(fixture("broken", "wrong_abi"));
  EXPECT_THAT(message, HasSubstr("ABI version " + std::to_string(kAbiVersion + 1)));
  EXPECT_THAT(message, HasSubstr("this program uses ABI version " + std::to_string(kAbiVersion)));
}

TEST(Loader, MismatchedSdkTypeSizes) {
  const std::string message = load_error_of(fixture("broken", "wrong_sizes"));
  EXPECT_THAT(message,
              HasSubstr("sizeof(Forecast) is " + std::to_string(sizeof(Forecast) + 8) +
                        " in the plugin and " + std::to_string(sizeof(Forecast)) + " here"));
}

TEST(Loader, UnresolvedSymbolFailsAtLoadTime) {
  const std::string message = load_error_of(fixture("broken", "unresolved_symbol"));
  EXPECT_THAT(message, HasSubstr("undefined symbol"));
  EXPECT_THAT(message, HasSubstr("foresight_fixture_function_nobody_defines"));
}

TEST(Loader, DuplicateNameInOneManifest) {
  EXPECT_THAT(load_error_of(fixture("broken", "duplicate_in_manifest")),
              HasSubstr("lists plugin 'same' twice"));
}

TEST(Loader, ScanRecordsBrokenLibrariesWithoutStopping) {
  PluginRegistry registry;
  registry.scan({kFixtures + "/broken", kFixtures + "/good"});
  EXPECT_EQ(registry.problems().size(), 6u);
  EXPECT_NE(registry.find("fixture_predictor"), nullptr);
  try {
    registry.create(PluginKind::predictor, "wrong_abi_predictor");
    FAIL() << "created a plugin from a library with the wrong ABI";
  } catch (const UnknownPluginError& error) {
    EXPECT_THAT(error.what(), HasSubstr("note: plugin library"));
    EXPECT_THAT(error.what(), HasSubstr("ABI version"));
  }
}

TEST(Loader, DuplicatePluginNameInOneDirectory) {
  PluginRegistry registry;
  registry.scan({kFixtures + "/twins"});
  try {
    registry.create(PluginKind::predictor, "twin");
    FAIL() << "an ambiguous plugin name was served";
  } catch (const UnknownPluginError& error) {
    EXPECT_THAT(error.what(), HasSubstr("offered by two libraries in one directory"));
    EXPECT_THAT(error.what(), HasSubstr("libduplicate_a.so"));
    EXPECT_THAT(error.what(), HasSubstr("libduplicate_b.so"));
  }
}

TEST(Loader, EarlierDirectoryShadowsALaterOne) {
  PluginRegistry registry;
  registry.scan({kFixtures + "/good", kFixtures + "/shadow"});
  EXPECT_TRUE(registry.problems().empty());
  ASSERT_NE(registry.find("fixture_predictor"), nullptr);
  EXPECT_THAT(registry.find("fixture_predictor")->library, HasSubstr("/good/"));
  EXPECT_EQ(registry.shadowed().size(), 2u);
}

TEST(Loader, FactoryThatThrowsIsTranslated) {
  PluginRegistry registry;
  registry.scan({kFixtures + "/throwing"});
  try {
    registry.create(PluginKind::predictor, "throwing_predictor");
    FAIL() << "no error from a throwing factory";
  } catch (const PluginError& error) {
    EXPECT_THAT(error.what(),
                HasSubstr("predictor plugin 'throwing_predictor' failed in its factory"));
    EXPECT_THAT(error.what(), HasSubstr("constructor refuses to run"));
  }
}

TEST(Loader, ConfigurationErrorFromAPluginIsRecognisedAtTheBoundary) {
  PluginRegistry registry;
  registry.scan({kFixtures + "/good"});
  auto planner = registry.create_as<Planner>("fixture_planner");
  EXPECT_THROW(call_plugin("planner 'p'", "configure()",
                           [&] { planner->configure(Params{}, PluginContext{}); }),
               PluginConfigurationError);
}

TEST(Loader, UnknownPluginNameSuggestsTheClosest) {
  PluginRegistry registry;
  registry.scan({kFixtures + "/good"});
  try {
    registry.create(PluginKind::predictor, "fixture_predicter");
    FAIL() << "an unknown name was served";
  } catch (const UnknownPluginError& error) {
    EXPECT_THAT(error.what(), HasSubstr("no predictor plugin named 'fixture_predicter'"));
    EXPECT_THAT(error.what(), HasSubstr("did you mean 'fixture_predictor'?"));
    EXPECT_THAT(error.what(), HasSubstr("available predictor plugins: fixture_predictor"));
  }
}

TEST(Loader, WrongKindIsRefused) {
  PluginRegistry registry;
  registry.scan({kFixtures + "/good"});
  EXPECT_THROW(registry.create(PluginKind::predictor, "fixture_planner"), UnknownPluginError);
}

TEST(Loader, LibraryOutlivesTheRegistryWhileAnInstanceLives) {
  const std::string path = fixture("good", "good");
  std::shared_ptr<Predictor> predictor;
  {
    PluginRegistry registry;
    registry.load_library(path);
    predictor = registry.create_as<Predictor>("fixture_predictor");
  }
  ASSERT_TRUE(library_is_mapped(path))
      << "the library was closed while an instance it made was alive";
  EXPECT_EQ(predictor->parameters().specs().size(), 1u);  // plugin code still callable
  predictor.reset();
  EXPECT_FALSE(library_is_mapped(path)) << "the library stayed loaded after its last instance";
}

volatile std::uintptr_t g_unmapped_address = 16;  // volatile: the compiler cannot see it is bad

TEST(CrashGuard, AFatalSignalInsideAPluginCallBecomesACrashNamingTheCallAndTheProgramGoesOn) {
  install_crash_guard();
  for (int attempt = 0; attempt < 2; ++attempt) {  // the guard still works after a crash
    try {
      call_plugin("predictor 'pof' (kf_cv) of agent uav0", "forecast()",
                  [] { *reinterpret_cast<volatile int*>(g_unmapped_address) = 1; });
      FAIL() << "no crash reported";
    } catch (const PluginCrash& crash) {
      EXPECT_THAT(crash.what(), HasSubstr("predictor 'pof' (kf_cv) of agent uav0 crashed in "
                                          "forecast(): signal 11"));
    }
  }
  try {  // nested: the crash is the inner call's, and stays a crash through the outer one
    call_plugin("outer", "a track update",
                [] { call_plugin("inner", "update()", [] { std::abort(); }); });
    FAIL() << "no crash reported";
  } catch (const PluginCrash& crash) {
    EXPECT_THAT(crash.what(), HasSubstr("inner crashed in update(): signal 6"));
  }
  EXPECT_THROW(call_plugin("p", "plan()", [] { throw std::runtime_error("no"); }), PluginError);
}

TEST(Loader, ALibraryThatKillsItsProcessWhenOpenedIsAProblemNotTheEnd) {
  PluginRegistry registry;
  registry.scan({kFixtures + "/crashing_init", kFixtures + "/good"});
  EXPECT_NE(registry.find("fixture_predictor"), nullptr) << "the scan stopped at the crash";
  EXPECT_EQ(registry.find("aborting_predictor"), nullptr);
  EXPECT_EQ(registry.find("segfaulting_predictor"), nullptr);
  ASSERT_EQ(registry.problems().size(), 2u);
  const std::string aborting = registry.problems()[0].message;
  EXPECT_THAT(aborting, HasSubstr(fixture("crashing_init", "aborting_initialiser")));
  EXPECT_THAT(aborting, HasSubstr("crashed while being opened (signal 6, Aborted)"));
  EXPECT_THAT(aborting, HasSubstr("licence server unreachable"));  // what it printed
  const std::string segfaulting = registry.problems()[1].message;
  EXPECT_THAT(segfaulting, HasSubstr(fixture("crashing_init", "segfaulting_initialiser")));
  EXPECT_THAT(segfaulting, HasSubstr("(signal 11, Segmentation fault)"));
  // A second registry of the same process reuses the verdicts, and says the same.
  PluginRegistry again;
  again.scan({kFixtures + "/crashing_init"});
  ASSERT_EQ(again.problems().size(), 2u);
  EXPECT_EQ(again.problems()[1].message, segfaulting);
}

TEST(Loader, AnExplicitLibraryThatKillsItsProcessIsALoadError) {
  const std::string message = load_error_of(fixture("crashing_init", "segfaulting_initialiser"));
  EXPECT_THAT(message, HasSubstr("libsegfaulting_initialiser.so"));
  EXPECT_THAT(message, HasSubstr("signal 11"));
}

TEST(Loader, AnExplicitLibraryListsWhatItOffers) {
  PluginRegistry registry;
  const std::vector<PluginInfo> offered = registry.load_library(fixture("good", "good"));
  ASSERT_EQ(offered.size(), 2u);
  EXPECT_EQ(offered[0].name, "fixture_predictor");
  EXPECT_EQ(offered[1].name, "fixture_planner");
  EXPECT_EQ(registry.load_library(fixture("good", "good")).size(), 2u);  // again: the same
}

TEST(Loader, AnExplicitLibraryPromotesItsPluginsOverAnEarlierDirectory) {
  PluginRegistry registry;
  registry.scan({kFixtures + "/good", kFixtures + "/shadow"});
  registry.load_library(fixture("shadow", "good_again"));
  ASSERT_NE(registry.find("fixture_predictor"), nullptr);
  EXPECT_THAT(registry.find("fixture_predictor")->library, HasSubstr("/shadow/"));
}

TEST(Loader, ADirectoryNamedAsALibraryIsSaidToBeOne) {
  EXPECT_THAT(load_error_of(kFixtures + "/good"), HasSubstr("is a directory"));
}

TEST(Loader, ADirectoryListedTwiceIsSearchedOnce) {
  PluginRegistry registry;
  registry.scan({kFixtures + "/good", kFixtures + "/good/", kFixtures + "/shadow"});
  EXPECT_EQ(registry.searched(),
            (std::vector<std::string>{kFixtures + "/good", kFixtures + "/shadow"}));
  EXPECT_TRUE(registry.problems().empty());
}

TEST(Loader, SearchPathOrderIsPipelineThenEnvironmentThenInstallLocation) {
  ASSERT_EQ(setenv("FORESIGHT_PLUGIN_PATH", "/env/one::/env/two", 1), 0);
  const auto path = plugin_search_path({"/from/yaml"});
  unsetenv("FORESIGHT_PLUGIN_PATH");
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[0], "/from/yaml");
  EXPECT_EQ(path[1], "/env/one");
  EXPECT_EQ(path[2], "/env/two");
  EXPECT_THAT(path[3], HasSubstr("lib/foresight/plugins"));
}

}  // namespace
}  // namespace foresight
