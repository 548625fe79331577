#include "cli/numeric_options.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "psc/errors.h"

namespace delpsc::cli {
namespace {

// strtod reads "nan", "inf" and "infinity" in any case, with a sign.
bool finite_text(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  return end == begin || std::isfinite(value);  // not a number at all: CLI11 has refused it already
}

void check_app(const CLI::App& app) {
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_type_name().rfind("FLOAT", 0) != 0) continue;
    for (const std::string& result : option->results()) {
      std::stringstream items(result);  // a list option keeps "a,b" in one result
      std::string item;
      while (std::getline(items, item, ','))
        if (!finite_text(item))
          throw InputError("option-not-finite", option->get_name(),
                           option->get_name() + " " + item + ": the value must be a finite number");
    }
  }
  for (const CLI::App* sub : app.get_subcommands()) check_app(*sub);
}

}  // namespace

void refuse_non_finite_options(const CLI::App& app) { check_app(app); }

}  // namespace delpsc::cli
