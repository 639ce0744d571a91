// gtests of rossini_rs4::CloudSetAssembler on synthetic camera streams: stamps on the clock's millisecond grid,
// delivery delays drawn from a seeded generator, frames compared as lists of stamps.
#include "rossini_rs4/cloud_set_assembler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using rossini_rs4::CameraCloud;
using rossini_rs4::CloudSetAssembler;

namespace {

struct Stream {
  double period;     ///< [s]
  double phase;      ///< [s] stamp of its first cloud
  double lag = 0.0;  ///< [s] added to every delivery delay (a camera slower to deliver than the others)
};

struct Delivery {
  double arrival;
  std::size_t camera;
  double stamp;
};

using Frames = std::vector<std::vector<double>>;

/// Every stream's clouds over [0, duration) s, stamped on the millisecond grid, delivered after a delay drawn
/// uniformly from [0, max_delay) (seed) and fed to an assembler in the order of arrival.
Frames assemble(const std::vector<Stream>& streams, double duration, double max_delay, unsigned seed,
                std::size_t skip_first = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> delay(0.0, max_delay);
  std::vector<Delivery> deliveries;
  for (std::size_t c = 0; c < streams.size(); ++c)
    for (double t = streams[c].phase; t < duration; t += streams[c].period)
      deliveries.push_back(
          {t + streams[c].lag + (max_delay > 0.0 ? delay(rng) : 0.0), c, std::round(t * 1000.0) / 1000.0});
  // A camera delivers in stamp order (one publisher, one connection): its delays must not reorder its clouds.
  std::stable_sort(deliveries.begin(), deliveries.end(),
                   [](const Delivery& a, const Delivery& b) { return a.arrival < b.arrival; });
  std::vector<double> newest(streams.size(), -1.0);
  std::vector<double> periods;
  for (const auto& s : streams) periods.push_back(s.period);
  CloudSetAssembler assembler(periods);
  Frames frames;
  for (std::size_t k = skip_first; k < deliveries.size(); ++k) {
    const Delivery& d = deliveries[k];
    EXPECT_GT(d.stamp, newest[d.camera]) << "the generator reordered camera " << d.camera;
    newest[d.camera] = d.stamp;
    CameraCloud cloud;
    cloud.camera = "cam" + std::to_string(d.camera);
    cloud.stamp = d.stamp;
    if (auto frame = assembler.add(d.camera, cloud)) {
      std::vector<double> stamps;
      for (std::size_t c = 0; c < frame->size(); ++c) {
        EXPECT_EQ((*frame)[c].camera, "cam" + std::to_string(c));
        stamps.push_back((*frame)[c].stamp);
      }
      frames.push_back(stamps);
    }
  }
  return frames;
}

/// The frames of `b` from the first one that `a` has too: a later start or other delays must not change them.
void expectSameFramesOnceAligned(const Frames& a, const Frames& b) {
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  const auto first = std::find(a.begin(), a.end(), b.front());
  ASSERT_NE(first, a.end()) << "the second run's first frame is not one of the first run's";
  const std::size_t offset = static_cast<std::size_t>(first - a.begin());
  ASSERT_GE(a.size(), offset + b.size() - 1);
  for (std::size_t k = 0; k + 1 < b.size(); ++k) EXPECT_EQ(a[offset + k], b[k]) << "frame " << k;
}

double spread(const std::vector<double>& frame) {
  return *std::max_element(frame.begin(), frame.end()) - *std::min_element(frame.begin(), frame.end());
}

constexpr double kT = 1.0 / 24.0;

}  // namespace

TEST(CloudSetAssembler, TwoCamerasNineteenMillisecondsApartPairEachCloudWithTheNearestOne) {
  // The pairing that made test/replay.test differ from its recording: the nearest partner is 19 ms later, not
  // 23 ms earlier, whichever camera happened to deliver first.
  const std::vector<Stream> streams{{kT, 0.010}, {kT, 0.029}};
  const Frames in_order = assemble(streams, 4.0, 0.0, 1);
  ASSERT_GE(in_order.size(), 94u);  // 4 s at 24 Hz, less the first and last frames
  for (const auto& f : in_order) {
    EXPECT_NEAR(f[1] - f[0], 0.019, 0.0015);
    EXPECT_LE(spread(f), 0.5 * kT);
  }
  // The first cloud of camera 0 missed (the replay subscribed late): the old rule then paired 23 ms apart.
  expectSameFramesOnceAligned(in_order, assemble(streams, 4.0, 0.0, 1, 1));
  for (unsigned seed = 2; seed < 12; ++seed)
    expectSameFramesOnceAligned(in_order, assemble(streams, 4.0, 0.015, seed, seed % 3));
}

TEST(CloudSetAssembler, WhenThePartnerBeforeIsNearerTheFrameIsCompletedWithoutWaiting) {
  // Camera 1 23 ms after camera 0 = 18.7 ms before camera 0's next: each frame takes camera 1's cloud before it.
  const std::vector<Stream> streams{{kT, 0.010}, {kT, 0.033}};
  for (unsigned seed = 1; seed < 6; ++seed) {
    const Frames frames = assemble(streams, 2.0, 0.010, seed, seed % 2);
    ASSERT_GE(frames.size(), 45u);
    // The first frame may have to take camera 1's first cloud, after it: there is none before.
    for (auto it = frames.begin() + 1; it != frames.end(); ++it) {
      const auto& f = *it;
      EXPECT_NEAR(f[0] - f[1], kT - 0.023, 0.0015);
      EXPECT_LE(spread(f), 0.5 * kT);
    }
  }
}

TEST(CloudSetAssembler, ACameraThatDeliversLaterThanTheAnchorByMoreThanAPeriodStillCompletesEveryFrame) {
  // Camera 1's clouds arrive 90 ms after they were taken, the anchor's at once: each frame is completed two anchor
  // clouds later, with the same clouds as on time.
  const Frames on_time = assemble({{kT, 0.010}, {kT, 0.029}}, 3.0, 0.0, 1);
  const Frames late = assemble({{kT, 0.010}, {kT, 0.029, 0.090}}, 3.0, 0.005, 4);
  EXPECT_GE(late.size(), on_time.size() - 3);
  expectSameFramesOnceAligned(on_time, late);
}

TEST(CloudSetAssembler, ThreeCamerasAThirdOfAPeriodApartStillGiveOneFramePerPeriod) {
  // No phase puts all three within half a period of each other: the frame waits for the nearer later cloud
  // instead of starving.
  const std::vector<Stream> streams{{kT, 0.0}, {kT, kT / 3.0}, {kT, 2.0 * kT / 3.0}};
  const Frames frames = assemble(streams, 2.0, 0.005, 7);
  EXPECT_GE(frames.size(), 46u);
  std::vector<double> used_1, used_2;
  for (auto it = frames.begin() + 1; it != frames.end(); ++it) {  // the first: cameras 1 and 2 only after it
    const auto& f = *it;
    EXPECT_LE(std::abs(f[1] - f[0]), 0.5 * kT + 0.001);
    EXPECT_LE(std::abs(f[2] - f[0]), 0.5 * kT + 0.001);
    used_1.push_back(f[1]);
    used_2.push_back(f[2]);
  }
  EXPECT_TRUE(std::adjacent_find(used_1.begin(), used_1.end()) == used_1.end()) << "a cloud fused twice";
  EXPECT_TRUE(std::adjacent_find(used_2.begin(), used_2.end()) == used_2.end()) << "a cloud fused twice";
}

TEST(CloudSetAssembler, TheSlowestCameraAnchorsAndEachFastCloudIsTheNearestOne) {
  const std::vector<Stream> streams{{1.0 / 30.0, 0.004}, {0.1, 0.050}};
  CloudSetAssembler probe({1.0 / 30.0, 0.1});
  EXPECT_EQ(probe.anchor(), 1u);
  const Frames frames = assemble(streams, 3.0, 0.008, 3);
  EXPECT_GE(frames.size(), 28u);
  double previous = -1.0;
  for (const auto& f : frames) {
    EXPECT_LE(std::abs(f[0] - f[1]), 0.5 / 30.0 + 0.001) << "not the 30 Hz cloud nearest the 10 Hz one";
    EXPECT_GT(f[0], previous);
    previous = f[0];
  }
}

TEST(CloudSetAssembler, ASilentCameraHoldsTheFrameARejectedCloudIsNotFusedAndARestartedClockStartsAgain) {
  CloudSetAssembler a({kT, kT});
  const auto cloud = [](double stamp) {
    CameraCloud c;
    c.stamp = stamp;
    return c;
  };
  EXPECT_FALSE(a.add(0, cloud(1.000)));
  EXPECT_FALSE(a.add(0, cloud(1.042)));  // camera 1 silent: no frame, however many clouds camera 0 sends
  EXPECT_FALSE(a.add(0, cloud(1.083)));
  auto f = a.add(1, cloud(1.090));
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ((*f)[0].stamp, 1.083) << "not the open frame nearest camera 1's new cloud";
  EXPECT_DOUBLE_EQ((*f)[1].stamp, 1.090);
  EXPECT_EQ(a.superseded(), 2u) << "the frames of 1.000 and 1.042 were never completed";
  EXPECT_FALSE(a.add(1, cloud(1.132))) << "camera 0 has no new cloud";
  a.forget(1);  // camera 1's next cloud was rejected
  EXPECT_FALSE(a.add(0, cloud(1.125))) << "fused camera 1's cloud from before the rejected one";
  f = a.add(1, cloud(1.173));
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ((*f)[0].stamp, 1.125);
  EXPECT_DOUBLE_EQ((*f)[1].stamp, 1.173);
  // The clock restarts (a new simulation, a bag played again): stamps near zero are taken, not ignored.
  EXPECT_FALSE(a.add(0, cloud(0.010)));
  f = a.add(1, cloud(0.029));
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ((*f)[0].stamp, 0.010);
  EXPECT_DOUBLE_EQ((*f)[1].stamp, 0.029);
}

TEST(CloudSetAssembler, RefusesNoCameraAndAPeriodThatIsNotPositive) {
  EXPECT_THROW(CloudSetAssembler({}), std::invalid_argument);
  EXPECT_THROW(CloudSetAssembler({kT, 0.0}), std::invalid_argument);
  EXPECT_THROW(CloudSetAssembler({std::numeric_limits<double>::quiet_NaN()}), std::invalid_argument);
  try {
    CloudSetAssembler({kT, -1.0});
    FAIL() << "a negative period was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("camera 1"), std::string::npos) << e.what();
  }
  CloudSetAssembler single({kT});
  CameraCloud c;
  c.stamp = 0.5;
  EXPECT_TRUE(single.add(0, c)) << "one camera: every cloud is a frame";
}
