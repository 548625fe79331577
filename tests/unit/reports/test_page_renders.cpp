// The report page opens in a real browser: headless Chromium loads
// index.html, its DOM holds the grid with one row per run, and a screenshot
// is taken.
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "reports/html_report.h"
#include "support/run_command.h"

namespace delpsc {
namespace {

using nlohmann::json;

const char* const kChromium =
    "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking "
    "--disable-component-update --disable-sync";

TEST(ReportPage, RendersInHeadlessChromium) {
  std::string templ = ::testing::TempDir() + "/page-XXXXXX";
  const std::string dir = ::mkdtemp(templ.data());
  ::mkdir((dir + "/cases").c_str(), 0755);
  const json results = {
      {"created", "test"},
      {"cases",
       {{{"id", "cube-coarse"}, {"case", "cube"}, {"params", {{"name", "coarse"}}}, {"verdict", "pass"},
         {"mesh", {{"outcome", "ok"}, {"seconds", 0.5}}},
         {"checks", {{"manifold", {{"status", "pass"}}}, {"topology", {{"status", "pass"}}}}},
         {"counts", {{"points", 120}, {"tetrahedra", 300}}}},
        {{"id", "wedge-fine"}, {"case", "wedge"}, {"params", {{"name", "fine"}}}, {"verdict", "fail"},
         {"mesh", {{"outcome", "ok"}, {"seconds", 1.5}}},
         {"checks", {{"manifold", {{"status", "fail"}, {"total_findings", 2},
                                   {"findings", {{{"kind", "edge-in-three-triangles"}, {"element", "patch:1"},
                                                  {"simplex", {3, 9}}, {"message", "edge (3, 9) in 3 triangles"}}}}}},
                     {"topology", {{"status", "pass"}}}}}}}}};
  write_html_report(results, nullptr, dir);

  const std::string profile = dir + "/profile";
  const auto dom = testing::run_command(std::string(kChromium) + " --user-data-dir=" + profile + " --dump-dom file://" +
                                        dir + "/index.html");
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  EXPECT_NE(dom.out.find("<table id=\"grid\">"), std::string::npos) << dom.out.substr(0, 500);
  EXPECT_NE(dom.out.find("wedge"), std::string::npos);
  EXPECT_NE(dom.out.find("class=\"fail\""), std::string::npos);

  const std::string png = dir + "/index.png";
  const auto shot = testing::run_command(std::string(kChromium) + " --user-data-dir=" + profile +
                                         " --window-size=1000,700 --screenshot=" + png + " file://" + dir + "/index.html");
  ASSERT_EQ(shot.exit_code, 0) << shot.err;
  struct stat st;
  ASSERT_EQ(::stat(png.c_str(), &st), 0);
  EXPECT_GT(st.st_size, 5000);  // a blank page compresses to far less

  const std::string page = testing::slurp(dir + "/cases/wedge-fine.html");
  EXPECT_NE(page.find("edge-in-three-triangles"), std::string::npos);  // the failing simplices are listed
}

}  // namespace
}  // namespace delpsc
