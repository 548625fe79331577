// Keeps README honest: every subcommand `delpsc --help` lists has a section
// "### `delpsc NAME`" in README.md, and every option its `--help` lists is
// named in that section. An option added to the CLI without a word in README
// fails here.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>

#include "support/run_command.h"

namespace delpsc {
namespace {

const std::string kBin = DELPSC_BINARY;
const std::string kReadme = std::string(DELPSC_SOURCE_DIR) + "/README.md";

// The subcommand names under "Subcommands:" in a --help text.
std::vector<std::string> subcommands(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  std::string line;
  bool inside = false;
  const std::regex entry(R"(^  ([a-z][a-z-]*)\s)");
  while (std::getline(in, line)) {
    if (line.rfind("Subcommands:", 0) == 0) inside = true;
    else if (inside && line.empty()) break;
    else if (std::smatch m; inside && std::regex_search(line, m, entry)) names.push_back(m[1]);
  }
  return names;
}

// The options a --help text lists, without --help: each by its long name
// ("--output") and its short one ("-o"), "" when it has none.
std::set<std::pair<std::string, std::string>> options(const std::string& help) {
  std::set<std::pair<std::string, std::string>> out;
  std::istringstream in(help);
  std::string line;
  const std::regex option(R"(^  (?:(-[a-zA-Z]),)?(--[a-z][a-z0-9-]*))");
  while (std::getline(in, line))
    if (std::smatch m; std::regex_search(line, m, option) && m[2] != "--help") out.insert({m[2], m[1]});
  return out;
}

// Whether README text names the option, by either of its names.
bool documents(const std::string& text, const std::pair<std::string, std::string>& option) {
  if (text.find(option.first) != std::string::npos) return true;
  return !option.second.empty() && text.find(option.second + " ") != std::string::npos;
}

// The README section "### `delpsc NAME`" up to the next heading of level <= 3.
std::string section(const std::string& readme, const std::string& name) {
  const std::string head = "### `delpsc " + name + "`";
  const auto at = readme.find(head);
  if (at == std::string::npos) return "";
  auto end = readme.find("\n### ", at + head.size());
  end = std::min(end, readme.find("\n## ", at + head.size()));
  return readme.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

TEST(Readme, EverySubcommandAndOptionIsDocumented) {
  const std::string readme = testing::slurp(kReadme);
  const auto top = testing::run_command(kBin + " --help");
  ASSERT_EQ(top.exit_code, 0) << top.err;
  const auto names = subcommands(top.out);
  ASSERT_GE(names.size(), 10u) << top.out;
  for (const auto& name : names) {
    const std::string text = section(readme, name);
    EXPECT_FALSE(text.empty()) << "README has no section \"### `delpsc " << name << "`\"";
    const auto help = testing::run_command(kBin + " " + name + " --help");
    ASSERT_EQ(help.exit_code, 0) << help.err;
    for (const auto& option : options(help.out))
      EXPECT_TRUE(documents(text, option)) << "README's section on `delpsc " << name << "` does not name " << option.first;
    for (const auto& sub : subcommands(help.out))  // e.g. `report merge`
      EXPECT_NE(text.find("delpsc " + name + " " + sub), std::string::npos)
          << "README's section on `delpsc " << name << "` does not show `" << name << " " << sub << "`";
  }
}

TEST(Readme, TheExitCodesTableListsEveryCode) {
  const std::string readme = testing::slurp(kReadme);
  const auto top = testing::run_command(kBin + " --help");
  for (const char* code : {"| 0 |", "| 1 |", "| 2 |", "| 3 |", "| 4 |"})
    EXPECT_NE(readme.find(code), std::string::npos) << "README's exit-code table lacks " << code;
  EXPECT_NE(top.out.find("4 undecided"), std::string::npos) << top.out;
}

// The parsers above, on a help text of known shape, so they cannot pass by
// finding nothing.
TEST(Readme, TheHelpParsersFindWhatIsThere) {
  const std::string help =
      "Usage: x [OPTIONS] SUBCOMMAND\n\nOptions:\n  -h,--help   Print\n  -o,--output TEXT  out\n"
      "  --lambda-rel FLOAT=0.015\n\nSubcommands:\n  mesh    Mesh\n  report  Report\n\n";
  EXPECT_EQ(subcommands(help), (std::vector<std::string>{"mesh", "report"}));
  using Option = std::pair<std::string, std::string>;
  EXPECT_EQ(options(help), (std::set<Option>{{"--output", "-o"}, {"--lambda-rel", ""}}));
  EXPECT_TRUE(documents("delpsc mesh IN -o OUT", {"--output", "-o"}));
  EXPECT_FALSE(documents("delpsc mesh IN", {"--output", "-o"}));
  EXPECT_EQ(section("a\n### `delpsc mesh`\nuses --rho\n### `delpsc x`\n", "mesh"), "### `delpsc mesh`\nuses --rho");
}

}  // namespace
}  // namespace delpsc
