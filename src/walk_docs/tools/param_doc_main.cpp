// walk_param_doc: prints docs/parameters.md, every process's parameter tables, from their ParamTable rows.
#include <cstdio>
#include <string_view>

#include "walk_docs/parameters_doc.hpp"

int main(int argc, char** argv) {
  const std::string_view option = argc > 1 ? argv[1] : "";
  if (option == "--help" || option == "-h") {
    std::puts(
        "Usage: walk_param_doc [--help] [--version] > docs/parameters.md\n"
        "Prints the feedback layers', the commander's, the planner's and the simulator's parameter tables (name,\n"
        "unit, default, range, live flag, meaning) as Markdown, from the same ParamTable rows the processes\n"
        "validate their parameters with.\n\n"
        "Options:\n  -h, --help   this text\n  --version    the version");
    return 0;
  }
  if (option == "--version") {
    std::puts("walk_param_doc 0.1.0");
    return 0;
  }
  if (!option.empty()) {
    std::fprintf(stderr, "walk_param_doc: error: unknown option %s\nRun with --help for more information.\n", argv[1]);
    return 2;
  }
  std::fputs(walk_docs::parameters_markdown().c_str(), stdout);
  return 0;
}
