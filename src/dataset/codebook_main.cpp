// Writes the codebook as this build derives it into DIR/README.md, as `vaup run` writes it
// beside a dataset, without a run (the `codebook` target: the committed datasets' README.md).
#include <cstdio>
#include <exception>

#include "dataset/codebook.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: vaup_codebook DIR\n");
    return 2;
  }
  try {
    vaup::dataset::write_codebook(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vaup_codebook: %s\n", e.what());
    return 2;
  }
  return 0;
}
