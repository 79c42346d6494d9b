// vireloc command-line entry point; subcommands are registered as they land.
#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  std::fprintf(stderr, "usage: vireloc <command> [args]\n");
  return 2;
}
