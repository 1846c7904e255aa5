#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "snake_dc/controller/activation_windows.hpp"

using snake_dc::controller::ActivationWindows;

namespace {

ActivationWindows make(double eta, double margin, double slope = 30.0) {
  ActivationWindows w;
  w.configure(eta, 0.0, slope, margin);
  return w;
}

}  // namespace

TEST(ActivationWindows, WeightsArePartitionOfUnityEverywhere) {
  auto windows = make(2.0 * M_PI, 0.2);
  std::vector<double> w(32);
  for (double tau = 0.0; tau < 10.0; tau += 0.37) {
    windows.update(tau, 0.6);
    ASSERT_GE(windows.size(), 2u);
    for (double s = -0.3; s <= 1.3; s += 0.01) {
      windows.weights(s, w.data());
      double sum = 0.0;
      for (std::size_t j = 0; j < windows.size(); ++j) {
        EXPECT_GE(w[j], -1e-15);
        sum += w[j];
      }
      EXPECT_NEAR(sum, 1.0, 1e-12) << "tau=" << tau << " s=" << s;
    }
  }
}

TEST(ActivationWindows, WeightIsOneInsideAndHalfAtBoundary) {
  auto windows = make(2.0 * M_PI, 0.0, 200.0);
  windows.update(0.3, 0.6);
  std::vector<double> w(32);
  for (std::size_t j = 0; j + 1 < windows.size(); ++j) {
    const auto& win = windows[j];
    windows.weights(win.s_right, w.data());
    EXPECT_NEAR(w[j], 0.5, 1e-12);  // the sigmoid is centred on the node
    EXPECT_NEAR(w[j + 1], 0.5, 1e-12);
    windows.weights(0.5 * (win.s_left + win.s_right), w.data());
    if (j > 0) {
      EXPECT_NEAR(w[j], 1.0, 1e-6);
    }
  }
}

TEST(ActivationWindows, BoundariesAreWaveNodesAndTravelAtOmegaOverEta) {
  const double eta = 2.0 * M_PI;
  const double omega = 1.5;
  auto windows = make(eta, 0.2);
  const double t0 = 1.0;
  windows.update(omega * t0, 0.6);
  const auto id = windows[1].id;
  const double s0 = windows[1].s_left;
  // The node really is a zero of the wave: eta s - omega t = k pi.
  EXPECT_NEAR(std::sin(eta * s0 - omega * t0), 0.0, 1e-12);
  const double t1 = t0 + 0.2;
  windows.update(omega * t1, 0.6);
  bool found = false;
  for (const auto& w : windows) {
    if (w.id != id) continue;
    found = true;
    EXPECT_NEAR((w.s_left - s0) / (t1 - t0), omega / eta, 1e-12);
    EXPECT_NEAR(w.s_right - w.s_left, M_PI / eta, 1e-12);
  }
  EXPECT_TRUE(found);
}

TEST(ActivationWindows, BornAtHeadWithNominalStateDiscardedAtTail) {
  const double eta = 2.0 * M_PI;
  const double margin = 0.2;
  auto windows = make(eta, margin);
  windows.update(0.0, 0.6);
  // Give every window a non-nominal state, as compliance would.
  for (std::size_t j = 0; j < windows.size(); ++j) {
    windows[j].amplitude = 1.0;
    windows[j].absition = 3.0;
  }
  const auto first_births = windows.births();
  const auto tail_id = windows[windows.size() - 1].id;
  // Advance until one window is born at the head.
  double tau = 0.0;
  while (windows.births() == first_births) {
    tau += 0.01;
    windows.update(tau, 0.6);
  }
  const auto& head = windows[0];
  EXPECT_EQ(head.id, first_births);
  EXPECT_DOUBLE_EQ(head.amplitude, 0.6);
  EXPECT_DOUBLE_EQ(head.absition, 0.0);
  EXPECT_DOUBLE_EQ(head.rate, 0.0);
  EXPECT_GT(head.s_right, -margin - 1e-12);
  EXPECT_LT(head.s_right, -margin + 0.01 / eta + 1e-12);
  // Advance until the old tail window's head-side boundary passes 1 + margin: it is gone.
  for (int i = 0; i < 2000; ++i) {
    tau += 0.01;
    windows.update(tau, 0.6);
  }
  for (const auto& w : windows) EXPECT_NE(w.id, tail_id);
  for (const auto& w : windows) {
    EXPECT_LT(w.s_left, 1.0 + margin);
    EXPECT_GT(w.s_right, -margin);
  }
}

TEST(ActivationWindows, CountAliveMatchesEta) {
  for (double eta : {M_PI, 2.0 * M_PI, 3.0 * M_PI, 4.5}) {
    for (double margin : {0.0, 0.2}) {
      auto windows = make(eta, margin);
      const double half_waves = (1.0 + 2.0 * margin) * eta / M_PI;
      for (double tau = 0.013; tau < 12.0; tau += 0.29) {
        windows.update(tau, 0.6);
        const auto n = static_cast<double>(windows.size());
        EXPECT_GE(n, std::floor(half_waves) + 1.0 - 1e-9) << eta << " " << margin << " " << tau;
        EXPECT_LE(n, std::ceil(half_waves) + 1.0 + 1e-9) << eta << " " << margin << " " << tau;
      }
    }
  }
  // One full wave on the body and no margin: the paper's three windows.
  auto paper = make(2.0 * M_PI, 0.0);
  paper.update(0.77, 0.6);
  EXPECT_EQ(paper.size(), 3u);
}

TEST(ActivationWindows, ReverseWaveBirthsAtTail) {
  auto windows = make(2.0 * M_PI, 0.2);
  windows.update(0.0, 0.6);
  const auto births = windows.births();
  double tau = 0.0;
  while (windows.births() == births) {
    tau -= 0.01;
    windows.update(tau, 0.6);
  }
  EXPECT_EQ(windows[windows.size() - 1].id, births);  // newest is the tail-most
}

TEST(ActivationWindows, CentralisedIsOneWindowOverTheWholeBodyThatNeverTravels) {
  // The paper's Fig. 3: one window spanning the body, weight 1 at every joint, kept with its
  // state however far the wave travels.
  ActivationWindows w;
  w.configure(2.0 * M_PI, 0.0, 30.0, 0.2, true);
  w.update(0.0, 1.0);
  ASSERT_EQ(w.size(), 1u);
  w[0].amplitude = 1.3;  // state the window carries
  for (double tau = 0.0; tau < 40.0; tau += 0.37) {
    w.update(tau, 1.0);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].id, 0u);
    EXPECT_EQ(w[0].amplitude, 1.3);
    EXPECT_EQ(w[0].s_left, 0.0);
    EXPECT_EQ(w[0].s_right, 1.0);
  }
  double weight = 0.0;
  for (double s : {-0.1, 0.0, 0.5, 1.0, 1.2}) {
    w.weights(s, &weight);
    EXPECT_EQ(weight, 1.0);
  }
  EXPECT_EQ(w.births(), 1u);
}
