#pragma once
/// What the simulator builds: terrain, obstacles, friction and the start pose, from a YAML world
/// file. Every random choice is drawn from `seed`.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace snake_dc::sim {

enum class Terrain { kFlat, kPegArray, kRockPile };

/// Axis-aligned region on the ground, m.
struct Region {
  double x_min = -1.0, x_max = 3.0, y_min = -1.0, y_max = 1.0;
};

/// Most pegs a world may ask for (the shipped fields have 330-600): more is refused at load.
constexpr double kMaxPegs = 20000;

struct PegArrayConfig {
  bool random = true;     ///< random field (density) or regular grid (spacing)
  double radius = 0.02;   ///< m
  double height = 0.15;   ///< m
  double spacing = 0.25;  ///< grid pitch, m
  double density = 12.0;  ///< pegs per m² (random)
  double min_gap = 0.10;  ///< minimum free distance between peg surfaces, m (random)
  Region region;
};

struct RockPileConfig {
  int count = 60;          ///< rocks
  double size_min = 0.04;  ///< rock edge length range, m
  double size_max = 0.12;
  double pile_height = 0.06;  ///< how far rocks sink/rise around the mean height, m
  Region region;
};

/// Where the snake starts: head position and the direction the head points.
struct StartPose {
  double x = 0.0, y = 0.0;  ///< head position, m
  double heading = 0.0;     ///< rad, direction of travel (head first)
  bool random = false;      ///< draw x, y, heading from the seed inside start_region
  std::uint64_t seed = 0;   ///< seed of the random start (0: the world seed), so poses vary over one obstacle field
  Region start_region{-0.3, 0.3, -0.3, 0.3};
  double clearance = 0.03;  ///< free space around the body required from obstacles, m
};

/// How the body may move: in the ground plane (planar root joint, dorsal joints welded, DART's
/// contacts) or in 3D under gravity (free root, every joint a module, compliant contacts).
enum class Physics { kPlanar, k3d };

struct WorldConfig {
  std::string name = "flat";
  Terrain terrain = Terrain::kFlat;
  /// `physics:` in the file; the rock pile is 3D only, flat ground and pegs are planar unless asked.
  Physics physics = Physics::kPlanar;
  std::uint64_t seed = 1;
  double ground_friction = 0.3;    ///< the skin's mu along the body axis (3D: on every contact)
  double lateral_friction = 0.3;   ///< the skin's mu across the body axis (anisotropy when different)
  double obstacle_friction = 0.2;  ///< mu between body and pegs; for rocks (3D) a cap on the skin's
  PegArrayConfig pegs;
  RockPileConfig rocks;
  StartPose start;
};

/// Thrown for a bad world file; what() names file, line, key and the expectation.
class WorldConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a world YAML file (see config/worlds/*.yaml). Throws WorldConfigError.
WorldConfig load_world_config(const std::string& path);

/// A peg (vertical cylinder) or rock (box) placed in the world.
struct Obstacle {
  double x = 0, y = 0, z = 0;           ///< centre, m
  double yaw = 0, pitch = 0, roll = 0;  ///< rad (rocks)
  double radius = 0;                    ///< pegs, m
  double sx = 0, sy = 0, sz = 0;        ///< rock box size, m
};

/// Obstacles of a world, deterministic for its seed. Random pegs keep min_gap from each other and,
/// for a given (not random) start, `start.clearance` from the straight start body of
/// `body_length` m behind the head (grids are not moved: a start inside one is an error later).
std::vector<Obstacle> place_obstacles(const WorldConfig& world, double body_length = 1.056,
                                      double body_radius = 0.0255);

}  // namespace snake_dc::sim
