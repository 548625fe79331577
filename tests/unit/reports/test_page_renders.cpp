// The report page opens in a real browser: headless Chromium loads
// index.html, its DOM holds the grid with one row per run, and a screenshot
// is taken. The same for the history page (history.html).
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "reports/history.h"
#include "reports/history_page.h"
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

// A 2x2 PNG, for the thumbnails.
const unsigned char kPng[] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
                              0x44, 0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x02, 0x00, 0x00,
                              0x00, 0xfd, 0xd4, 0x9a, 0x73, 0x00, 0x00, 0x00, 0x12, 0x49, 0x44, 0x41, 0x54, 0x78,
                              0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xf0, 0x1f, 0x08, 0x19, 0x18, 0x18, 0x00, 0x1f, 0xee,
                              0x03, 0xfd, 0x12, 0x3d, 0xca, 0x52, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44,
                              0xae, 0x42, 0x60, 0x82};

json night(const std::string& a_verdict, double b_seconds) {
  const auto run = [](const std::string& id, const std::string& v, double s) {
    return json{{"id", id}, {"verdict", v}, {"mesh", {{"seconds", s}}}, {"counts", {{"points", 500}}},
                {"pictures", {"surface.png"}}};
  };
  return {{"format", "delpsc-report"}, {"cases", {run("anchor-fine", a_verdict, 3), run("box-coarse", "pass", b_seconds)}}};
}

TEST(HistoryPage, RendersInHeadlessChromium) {
  std::string templ = ::testing::TempDir() + "/history-XXXXXX";
  const std::string dir = ::mkdtemp(templ.data());
  const char* const nights[] = {"2026-12-14", "2026-12-15", "2026-12-16"};
  for (int i = 0; i < 3; ++i) {
    const std::string folder = dir + "/" + nights[i];
    for (const char* id : {"anchor-fine", "box-coarse"}) {
      ::mkdir(folder.c_str(), 0755), ::mkdir((folder + "/cases").c_str(), 0755);
      ::mkdir((folder + "/cases/" + id).c_str(), 0755);
      std::ofstream(folder + "/cases/" + id + "/surface.png", std::ios::binary)
          .write(reinterpret_cast<const char*>(kPng), sizeof(kPng));
    }
    std::ofstream(folder + "/results.json") << night(i < 2 ? "pass" : "fail", 1.0 + i).dump();
  }
  rebuild_history(dir);

  const std::string profile = dir + "/profile";
  const auto dom = testing::run_command(std::string(kChromium) + " --user-data-dir=" + profile + " --dump-dom file://" +
                                        dir + "/history.html");
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  const std::string& page = dom.out;
  ASSERT_NE(page.find("<table id=\"cases\">"), std::string::npos) << page.substr(0, 500);
  // The newly failing case heads the table, with its thumbnail.
  const auto anchor = page.find("class=\"newly-failing\""), box = page.find("2026-12-16/cases/box-coarse.html");
  ASSERT_NE(anchor, std::string::npos);
  EXPECT_LT(anchor, box);
  EXPECT_NE(page.find("src=\"2026-12-16/cases/anchor-fine/surface.png\""), std::string::npos);
  EXPECT_NE(page.find("<path d=\"M"), std::string::npos);  // the trend lines were drawn

  const std::string png = dir + "/history.png";
  const auto shot = testing::run_command(std::string(kChromium) + " --user-data-dir=" + profile +
                                         " --window-size=1200,800 --screenshot=" + png + " file://" + dir +
                                         "/history.html");
  ASSERT_EQ(shot.exit_code, 0) << shot.err;
  struct stat st;
  ASSERT_EQ(::stat(png.c_str(), &st), 0);
  EXPECT_GT(st.st_size, 5000);
}

}  // namespace
}  // namespace delpsc
