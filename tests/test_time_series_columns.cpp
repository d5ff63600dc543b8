// timeseries.tsv's columns come from one table (run/TimeSeriesColumns): the README names every column
// with its unit, and the written stress parts add up to the total, the non-contact part included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "CliHarness.hpp"
#include "shearjam/io/TsvTable.hpp"
#include "shearjam/run/TimeSeriesColumns.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

TEST_F(Cli, ReadmeNamesEveryTimeSeriesColumnWithItsUnit) {
  std::string readme = readFile(sourceDir() / "README.md");
  std::replace(readme.begin(), readme.end(), '\n', ' ');
  std::string collapsed;  // the README wraps lines: compare with single spaces
  for (char c : readme)
    if (c != ' ' || collapsed.empty() || collapsed.back() != ' ') collapsed += c;
  for (const app::TimeSeriesColumn& c : app::timeSeriesColumns()) {
    const std::string entry = "`" + std::string(c.name) + "` (" + c.unit;
    EXPECT_NE(collapsed.find(entry), std::string::npos) << "README.md's Outputs do not list " << entry << ")";
  }
}

// With the repulsion on, sigma_xy = contact + non-contact + lubrication + solvent (2 gdot E_hat_xy =
// gdot), row by row, and the non-contact part is not zero: it is the repulsion's, written beside the
// contacts' (it was computed and not written before).
TEST_F(Cli, StressPartsAddUpToTheTotalWithTheNonContactPart) {
  const Outcome o = shearjam("run --quiet --set system.particles=32 --set system.area_fraction=0.74 "
                             "--set effects.repulsion=on --set protocol.stage=1 --set protocol.max_strain=0.05 "
                             "--out run");
  ASSERT_EQ(o.status, 0) << o.err;
  const io::TsvData t = io::readTsv(dir_ / "run" / "timeseries.tsv");
  ASSERT_GT(t.rows.size(), 2u);
  const auto total = t.column("sigma_xy"), contact = t.column("contact_sigma_xy"),
             nonContact = t.column("noncontact_sigma_xy"), lubrication = t.column("lubrication_sigma_xy"),
             rate = t.column("shear_rate");
  Real largestNonContact = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const Real scale = std::abs(contact[r]) + std::abs(nonContact[r]) + std::abs(lubrication[r]) + std::abs(rate[r]);
    EXPECT_NEAR(total[r], contact[r] + nonContact[r] + lubrication[r] + rate[r], 1e-8 * scale) << "row " << r;
    largestNonContact = std::max(largestNonContact, std::abs(nonContact[r]));
  }
  EXPECT_GT(largestNonContact, 1e-3) << "the repulsion's stress is not in noncontact_sigma_xy";
}

}  // namespace
}  // namespace shearjam
