// bench_cube_tube: the time to build the tubes of cubes of thesis section 6.1.3 (Alg. 9, line 4) for every link of
// the mpo500_ur10e from q_i to q_f of the mobile_predictable cell (the straight joint path, 201 samples per link),
// for three lambda_h, without and with the cell's two obstacles (lowered to 0.25 m below the lowest link point: the
// straight joint path runs through them, and a planned path would pass them, so the bench keeps them in reach of the
// largest cubes only). Prints a table; run by ./rossini bench.
#include "rossini_mobile/cube_tube.h"

#include <rossini_core/description.h>
#include <rossini_core/kinematics.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

int main() {
  using rossini_core::Vec3;
  const std::string dir = ROSSINI_DESCRIPTION_DIR;
  const auto cell = rossini_core::loadCell(dir + "/cells/mobile_predictable.yaml", dir);
  const auto model = rossini_core::loadRobotModel(dir, cell.robot("arm").model);
  const auto chain = model.chain();
  const Eigen::VectorXd qi = cell.robot("arm").home, qf = cell.task("1").goals.front();
  const auto paths = rossini_mobile::linkCentrePaths(chain, qi, qf, 200);
  const std::size_t links = paths.size();
  double lowest = 1e9;
  for (const auto& p : paths)
    for (const auto& x : p) lowest = std::min(lowest, x.z());
  std::vector<rossini_mobile::ObstacleBox> obstacles = rossini_mobile::obstacleBoxes(cell);
  for (auto& o : obstacles) o.box.max.z() = lowest - 0.25;
  std::printf(
      "tubes of cubes (6.1.3) for %zu links of mpo500_ur10e, q_i -> q_f, 201 samples per link, 50 builds each\n",
      links);
  std::printf("| lambda_h [m] | obstacles | cubes | median [ms] | max [ms] |\n|---|---|---|---|---|\n");
  for (const double lambda : {0.1, 0.3, 0.6}) {
    for (const bool with_obstacles : {false, true}) {
      rossini_mobile::CubeTubeOptions o;
      o.max_edge = lambda;
      std::vector<double> ms;
      std::size_t cubes = 0;
      for (int rep = 0; rep < 50; ++rep) {
        cubes = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (const auto& p : paths)
          cubes += rossini_mobile::buildCubeTube(p, with_obstacles ? obstacles : decltype(obstacles){}, o).cubes.size();
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
      std::sort(ms.begin(), ms.end());
      std::printf("| %.1f | %s | %zu | %.2f | %.2f |\n", lambda, with_obstacles ? "2 (below)" : "none", cubes,
                  ms[ms.size() / 2], ms.back());
    }
  }
  return 0;
}
