// Image counts (Engine::positions_at with images, particles.h5 /snapshots/NNNN/image): the
// signed number of box sides each particle crossed per axis, so that position + image L is the
// unwrapped position. Checked against free flight (x(t) = x(0) + v t exactly, in 2D and 3D, on
// cells and on neighbour lists), against the minimum-image displacement between snapshots close
// in time in a colliding run, and through a checkpoint and --resume.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/h5.hpp"
#include "particles/engine.hpp"
#include "particles/run.hpp"
#include "support/command.hpp"

namespace freecool::particles {
namespace {

namespace fs = std::filesystem;

// Particles on parallel lines along `direction` (a lattice vector of the box, so that every
// line closes on itself in the periodic box), each line through its own point and each
// particle with its own speed along it: relative velocities lie along the lines, so two
// particles can meet only where their lines come within a diameter, and the test checks
// that none do.
template <int D>
struct FreeFlight {
  double box_side;
  std::array<double, D> direction;
  std::vector<double> positions, velocities;
};

template <int D>
double line_distance(const std::array<double, D>& a, const std::array<double, D>& b,
                     const std::array<double, D>& unit, double box_side) {
  // The smallest distance between the line through a and the periodic images of the line
  // through b, over the images within a few boxes (the lines are lattice directions of at
  // most 3 sides per axis, so nearer images are among them).
  double best = 1e300;
  constexpr int reach = 4;
  std::array<int, D> k{};
  for (k.fill(-reach);;) {
    std::array<double, D> r;
    double along = 0.0;
    for (int d = 0; d < D; ++d) {
      r[d] = a[d] - b[d] - box_side * k[d];
      along += r[d] * unit[d];
    }
    double perpendicular2 = 0.0;
    for (int d = 0; d < D; ++d) perpendicular2 += std::pow(r[d] - along * unit[d], 2);
    best = std::min(best, std::sqrt(perpendicular2));
    int d = 0;
    while (d < D && ++k[d] > reach) k[d++] = -reach;
    if (d == D) break;
  }
  return best;
}

template <int D>
FreeFlight<D> free_flight() {
  FreeFlight<D> f;
  f.box_side = 16.0;
  if constexpr (D == 2)
    f.direction = {1.0, 2.0};
  else
    f.direction = {1.0, -2.0, 3.0};
  double norm = 0.0;
  for (double c : f.direction) norm += c * c;
  norm = std::sqrt(norm);
  for (double& c : f.direction) c /= norm;
  const std::vector<double> speeds = {0.7, -1.3, 2.1, -0.45};
  const double start[3] = {0.5, 1.0, 2.0}, step[3] = {3.0, 2.5, 4.1};  // lines well apart
  for (std::size_t i = 0; i < speeds.size(); ++i)
    for (int d = 0; d < D; ++d) {
      f.positions.push_back(std::fmod(start[d] + step[d] * double(i), f.box_side));
      f.velocities.push_back(speeds[i] * f.direction[d]);
    }
  return f;
}

template <int D>
void expect_unwrapped_displacement_is_v_t(double neighbour_skin) {
  const FreeFlight<D> f = free_flight<D>();
  const std::size_t n = f.velocities.size() / D;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j) {
      std::array<double, D> a, b;
      for (int d = 0; d < D; ++d) {
        a[d] = f.positions[i * D + d];
        b[d] = f.positions[j * D + d];
      }
      ASSERT_GT(line_distance<D>(a, b, f.direction, f.box_side), 1.5) << i << " " << j;
    }
  EngineParameters parameters;
  parameters.box_side = f.box_side;
  parameters.neighbour_skin = neighbour_skin;
  Engine<D> engine(parameters, f.positions, f.velocities);
  ASSERT_EQ(engine.uses_neighbour_lists(), neighbour_skin > 0.0);
  std::vector<double> x;
  std::vector<std::int32_t> image;
  engine.positions_at(0.0, x, image);
  for (std::int32_t m : image) EXPECT_EQ(m, 0);
  std::int32_t most_crossed = 0;
  for (const double t : {0.37, 5.0, 41.3, 150.0, 1000.0}) {
    AdvanceLimits limits;
    limits.true_time = t;
    engine.advance(limits);
    ASSERT_EQ(engine.counts().pair_events(), 0);  // free flight all along
    engine.positions_at(t, x, image);
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double unwrapped = x[k] + double(image[k]) * f.box_side;
      const double expected = f.positions[k] + f.velocities[k] * t;
      EXPECT_NEAR(unwrapped, expected, 1e-12 * (std::abs(f.velocities[k]) * t + f.box_side))
          << D << "D particle " << k / D << " axis " << k % D << " t " << t;
      EXPECT_EQ(image[k], std::int32_t(std::floor(expected / f.box_side)));
      most_crossed = std::max(most_crossed, std::abs(image[k]));
    }
  }
  EXPECT_GT(most_crossed, 50);  // many crossings of both faces along every axis
  EXPECT_GT(engine.counts().cell_crossing + engine.counts().list_updates, 1000);
}

TEST(ImageCounts, FreeFlightUnwrappedDisplacementIsVelocityTimesTime2D) {
  expect_unwrapped_displacement_is_v_t<2>(0.0);  // cells
  expect_unwrapped_displacement_is_v_t<2>(0.5);  // neighbour lists
}

TEST(ImageCounts, FreeFlightUnwrappedDisplacementIsVelocityTimesTime3D) {
  expect_unwrapped_displacement_is_v_t<3>(0.0);
  expect_unwrapped_displacement_is_v_t<3>(0.5);
}

TEST(ImageCounts, InputPositionsOutsideTheBoxStartWithTheirImages) {
  EngineParameters parameters;
  parameters.box_side = 10.0;
  const std::vector<double> positions = {21.0, -3.0, 5.0, 5.0, -12.5, 37.25};
  const std::vector<double> velocities = {0.1, 0.0, -0.1, 0.0, 0.0, 0.1};
  Engine<2> engine(parameters, positions, velocities);
  std::vector<double> x;
  std::vector<std::int32_t> image;
  engine.positions_at(0.0, x, image);
  EXPECT_EQ(image, (std::vector<std::int32_t>{2, -1, 0, 0, -2, 3}));
  for (std::size_t k = 0; k < x.size(); ++k) EXPECT_DOUBLE_EQ(x[k] + 10.0 * image[k], positions[k]);
}

RunOptions quiet() {
  RunOptions o;
  o.progress = false;
  o.handle_signals = false;
  return o;
}

fs::path scratch(const std::string& name) {
  const auto dir = freecool::testing::scratch_directory("freecool_image_counts_test") / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A small cooling gas with snapshots every 0.02 in tau (about 0.2 collisions per particle):
// particles move much less than half a box between snapshots, so each displacement is the
// minimum-image one.
std::string cooling_case(int dimension, double stop_tau, const std::string& system) {
  std::string taus;
  for (int k = 0; k <= 30; ++k) taus += fmt::format("{}{}", k ? ", " : "", 0.02 * k);
  return fmt::format(
      "[system]\ndimension = {}\nparticles = 300\nrestitution = 0.9\n{}"
      "[preparation]\nseed = 5\nequilibration_collisions = 5\n[run]\nstop_tau = {}\ntc = 1e-5\n"
      "[output]\nsamples_per_decade = 5\nsnapshots_tau = [{}]\n",
      dimension, system, stop_tau, taus);
}

struct Snapshots {
  std::vector<std::vector<double>> position;
  std::vector<std::vector<std::int64_t>> image;
  double box_side;
};

Snapshots read_snapshots(const fs::path& dir) {
  h5::InputFile file(dir / "particles.h5");
  auto group = file.open_group("snapshots");
  Snapshots s;
  for (const auto& name : group.children()) {
    auto g = group.open_group(name);
    s.position.push_back(g.read_doubles("position"));
    s.image.push_back(g.read_integers("image"));
    s.box_side = g.read_doubles_attribute("box").front();
  }
  return s;
}

void expect_images_follow_the_minimum_image_displacements(const Snapshots& s) {
  const double L = s.box_side;
  std::int64_t changed = 0;
  for (std::size_t k = 1; k < s.position.size(); ++k)
    for (std::size_t c = 0; c < s.position[k].size(); ++c) {
      const double wrapped = s.position[k][c] - s.position[k - 1][c];
      const double nearest = wrapped - L * std::round(wrapped / L);
      ASSERT_LT(std::abs(nearest), 0.3 * L);  // the premise: far less than half a box
      const double unwrapped = wrapped + L * double(s.image[k][c] - s.image[k - 1][c]);
      EXPECT_NEAR(unwrapped, nearest, 1e-9 * L) << "snapshot " << k << " coordinate " << c;
      changed += s.image[k][c] != s.image[k - 1][c];
    }
  for (std::int64_t m : s.image.front()) EXPECT_EQ(m, 0);  // the prepared state
  EXPECT_GT(changed, 20) << "crossings between the snapshots";
}

TEST(ImageCounts, SnapshotImagesFollowTheDisplacementsOfACollidingRun) {
  // 2D on cells, 3D on cells and on neighbour lists (dense hard spheres).
  for (const auto& [dimension, system] :
       {std::pair{2, std::string("packing_fraction = 0.05\n[potential]\nphi = -1e-3\n")},
        std::pair{3, std::string("packing_fraction = 0.05\n")},
        std::pair{3, std::string("packing_fraction = 0.4\n")}}) {
    const auto dir = scratch(fmt::format("run{}", dimension));
    ASSERT_TRUE(run_particles(parse_case(cooling_case(dimension, 0.6, system), "t"), dir, quiet())
                    .completed);
    expect_images_follow_the_minimum_image_displacements(read_snapshots(dir));
  }
}

TEST(ImageCounts, AResumedRunHasTheImageCountsOfAnUninterruptedOne) {
  for (const auto& [dimension, system] :
       {std::pair{2, std::string("packing_fraction = 0.05\n[potential]\nphi = -1e-3\n")},
        std::pair{3, std::string("packing_fraction = 0.4\n")}}) {
    const auto whole = scratch("whole"), split = scratch("split");
    ASSERT_TRUE(run_particles(parse_case(cooling_case(dimension, 0.6, system), "w"), whole, quiet())
                    .completed);
    // Stopped off the snapshot clock, then resumed from the checkpoint.
    ASSERT_TRUE(run_particles(parse_case(cooling_case(dimension, 0.313, system), "s"), split, quiet())
                    .completed);
    RunOptions resume = quiet();
    resume.resume = true;
    ASSERT_TRUE(run_particles(parse_case(cooling_case(dimension, 0.6, system), "s"), split, resume)
                    .completed);
    const Snapshots a = read_snapshots(whole), b = read_snapshots(split);
    ASSERT_EQ(a.image.size(), 31u);
    ASSERT_EQ(b.image.size(), a.image.size());
    for (std::size_t k = 0; k < a.image.size(); ++k) {
      EXPECT_EQ(a.image[k], b.image[k]) << dimension << "D snapshot " << k;
      EXPECT_EQ(a.position[k], b.position[k]) << dimension << "D snapshot " << k;
    }
    expect_images_follow_the_minimum_image_displacements(b);
  }
}

}  // namespace
}  // namespace freecool::particles
