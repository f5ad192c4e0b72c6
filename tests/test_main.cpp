#define BOOST_TEST_MODULE vaup
#include <fmt/core.h>
#include <stdlib.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>

// Every vaup a test starts without naming a store uses the shared one (cli/paths.hpp, rule 4):
// here one per test process, so that no test reads units another computed, nor the user's cache.
struct OwnSharedStore {
  std::filesystem::path cache =
      std::filesystem::temp_directory_path() / fmt::format("vaup_test_cache_{}", ::getpid());
  OwnSharedStore() {
    std::filesystem::remove_all(cache);
    ::setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    ::unsetenv("VAUP_STORE");
  }
  ~OwnSharedStore() {
    std::error_code ignored;
    std::filesystem::remove_all(cache, ignored);
  }
};
BOOST_TEST_GLOBAL_FIXTURE(OwnSharedStore);
