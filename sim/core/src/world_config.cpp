#include "snake_dc/sim/world_config.hpp"

#include <yaml-cpp/yaml.h>

#include "snake_dc/yaml/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <set>
#include <unordered_map>

namespace snake_dc::sim {
namespace {

using Reader = yaml::YamlReader<WorldConfigError>;

/// Reads a world Region (x_min, x_max, y_min, y_max) over its defaults.
void read_region(const Reader& r, const YAML::Node& n, const std::string& key, Region& region) {
  r.only(n, key, {"x_min", "x_max", "y_min", "y_max"});
  if (n["x_min"]) region.x_min = r.number(n["x_min"], key + ".x_min", -1e3, 1e3);
  if (n["x_max"]) region.x_max = r.number(n["x_max"], key + ".x_max", -1e3, 1e3);
  if (n["y_min"]) region.y_min = r.number(n["y_min"], key + ".y_min", -1e3, 1e3);
  if (n["y_max"]) region.y_max = r.number(n["y_max"], key + ".y_max", -1e3, 1e3);
  if (!(region.x_min < region.x_max && region.y_min < region.y_max))
    throw WorldConfigError(r.at(n) + ": key '" + key + "': expected x_min < x_max and y_min < y_max");
}

/// Pegs a field asks for: density x area (random) or the grid's points.
double peg_count(const PegArrayConfig& p) {
  const double w = p.region.x_max - p.region.x_min, h = p.region.y_max - p.region.y_min;
  if (p.random) return p.density * w * h;
  return (std::floor(w / p.spacing + 1e-9) + 1) * (std::floor(h / p.spacing + 1e-9) + 1);
}

/// world.pegs: the field's layout, sizes and region (at most kMaxPegs pegs).
void read_pegs(const Reader& r, const YAML::Node& p, PegArrayConfig& pegs) {
  r.only(p, "pegs", {"layout", "radius", "height", "spacing", "density", "min_gap", "region"});
  if (p["layout"]) {
    const std::string l = p["layout"].Scalar();
    if (l != "grid" && l != "random") r.fail(p["layout"], "pegs.layout", "expected grid or random, got '" + l + "'");
    pegs.random = l == "random";
  }
  if (p["radius"]) pegs.radius = r.number(p["radius"], "pegs.radius", 0.001, 1.0);
  if (p["height"]) pegs.height = r.number(p["height"], "pegs.height", 0.01, 5.0);
  if (p["spacing"]) pegs.spacing = r.number(p["spacing"], "pegs.spacing", 0.01, 10.0);
  if (p["density"]) pegs.density = r.number(p["density"], "pegs.density", 0.0, 1000.0);
  if (p["min_gap"]) pegs.min_gap = r.number(p["min_gap"], "pegs.min_gap", 0.0, 10.0);
  if (p["region"]) read_region(r, p["region"], "pegs.region", pegs.region);
  if (!pegs.random && pegs.spacing <= 2 * pegs.radius)
    r.fail(p["spacing"] ? p["spacing"] : p, "pegs.spacing", "expected more than 2 x radius so pegs do not overlap");
  // A field of millions of pegs is a typo, and would take hours to place and build (found by fuzz_world_config).
  if (const double n = peg_count(pegs); n > kMaxPegs) {
    const char* key = pegs.random ? "pegs.density" : "pegs.spacing";
    r.fail(p[pegs.random ? "density" : "spacing"] ? p[pegs.random ? "density" : "spacing"] : p, key,
           "expected at most " + std::to_string(static_cast<int>(kMaxPegs)) + " pegs over pegs.region, got " +
               std::to_string(std::llround(n)));
  }
}

}  // namespace

WorldConfig load_world_config(const std::string& path) {
  const YAML::Node root = Reader::load(path, "world file");
  Reader r{path};
  if (!root.IsMap() || !root["world"]) throw WorldConfigError(path + ": expected a top-level 'world:' map");
  const YAML::Node w = root["world"];
  r.only(w, "world",
         {"name", "terrain", "physics", "seed", "ground_friction", "lateral_friction", "obstacle_friction", "pegs",
          "rocks", "start"});
  WorldConfig c;
  if (w["name"]) c.name = w["name"].Scalar();
  if (w["terrain"]) {
    const std::string t = w["terrain"].Scalar();
    if (t == "flat")
      c.terrain = Terrain::kFlat;
    else if (t == "peg_array")
      c.terrain = Terrain::kPegArray;
    else if (t == "rock_pile")
      c.terrain = Terrain::kRockPile;
    else
      r.fail(w["terrain"], "world.terrain", "expected one of flat, peg_array, rock_pile, got '" + t + "'");
  }
  c.physics = c.terrain == Terrain::kRockPile ? Physics::k3d : Physics::kPlanar;
  if (w["physics"]) {
    const std::string p = w["physics"].Scalar();
    if (p == "planar")
      c.physics = Physics::kPlanar;
    else if (p == "3d")
      c.physics = Physics::k3d;
    else
      r.fail(w["physics"], "world.physics", "expected planar or 3d, got '" + p + "'");
    if (c.terrain == Terrain::kRockPile && c.physics == Physics::kPlanar)
      r.fail(w["physics"], "world.physics", "expected 3d for terrain rock_pile (a rock pile has no planar model)");
  }
  if (w["seed"]) c.seed = static_cast<std::uint64_t>(r.number(w["seed"], "world.seed", 0, 4294967295.0));
  if (w["ground_friction"]) c.ground_friction = r.number(w["ground_friction"], "world.ground_friction", 0, 5);
  c.lateral_friction = c.ground_friction;
  if (w["lateral_friction"]) c.lateral_friction = r.number(w["lateral_friction"], "world.lateral_friction", 0, 5);
  if (w["obstacle_friction"]) c.obstacle_friction = r.number(w["obstacle_friction"], "world.obstacle_friction", 0, 5);
  if (const auto p = w["pegs"]) read_pegs(r, p, c.pegs);
  if (const auto k = w["rocks"]) {
    r.only(k, "rocks", {"count", "size_min", "size_max", "pile_height", "region"});
    if (k["count"]) c.rocks.count = static_cast<int>(r.number(k["count"], "rocks.count", 0, 5000));
    if (k["size_min"]) c.rocks.size_min = r.number(k["size_min"], "rocks.size_min", 0.005, 2.0);
    if (k["size_max"]) c.rocks.size_max = r.number(k["size_max"], "rocks.size_max", 0.005, 2.0);
    if (k["pile_height"]) c.rocks.pile_height = r.number(k["pile_height"], "rocks.pile_height", 0.0, 2.0);
    if (k["region"]) read_region(r, k["region"], "rocks.region", c.rocks.region);
    if (c.rocks.size_min > c.rocks.size_max) r.fail(k, "rocks.size_min", "expected size_min <= size_max");
  }
  if (const auto s = w["start"]) {
    r.only(s, "start", {"x", "y", "heading", "random", "seed", "region", "clearance"});
    if (s["x"]) c.start.x = r.number(s["x"], "start.x", -1e3, 1e3);
    if (s["y"]) c.start.y = r.number(s["y"], "start.y", -1e3, 1e3);
    if (s["heading"]) c.start.heading = r.number(s["heading"], "start.heading", -10, 10);
    if (s["random"]) c.start.random = r.boolean(s["random"], "start.random");
    if (s["seed"]) c.start.seed = static_cast<std::uint64_t>(r.number(s["seed"], "start.seed", 0, 4294967295.0));
    if (s["region"]) read_region(r, s["region"], "start.region", c.start.start_region);
    if (s["clearance"]) c.start.clearance = r.number(s["clearance"], "start.clearance", 0, 1);
  }
  return c;
}

std::vector<Obstacle> place_obstacles(const WorldConfig& w, double body_length, double body_radius) {
  std::vector<Obstacle> out;
  std::mt19937_64 rng(w.seed * 0x9E3779B97F4A7C15ull + 17);
  if (w.terrain == Terrain::kPegArray) {
    const auto& p = w.pegs;
    if (!p.random) {
      for (double x = p.region.x_min; x <= p.region.x_max + 1e-9; x += p.spacing)
        for (double y = p.region.y_min; y <= p.region.y_max + 1e-9; y += p.spacing)
          out.push_back({x, y, p.height / 2, 0, 0, 0, p.radius, 0, 0, 0});
    } else {
      const double area = (p.region.x_max - p.region.x_min) * (p.region.y_max - p.region.y_min);
      const auto wanted = static_cast<std::size_t>(std::lround(p.density * area));
      std::uniform_real_distribution<double> ux(p.region.x_min, p.region.x_max), uy(p.region.y_min, p.region.y_max);
      const double min_centre = 2 * p.radius + p.min_gap;
      // The start body: a segment from the head backwards along the heading.
      const double hx = w.start.x, hy = w.start.y;
      const double tx = hx - body_length * std::cos(w.start.heading), ty = hy - body_length * std::sin(w.start.heading);
      auto clear_of_start = [&](double x, double y) {
        if (w.start.random) return true;
        const double dx = tx - hx, dy = ty - hy;
        const double t = std::clamp(((x - hx) * dx + (y - hy) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
        return std::hypot(hx + t * dx - x, hy + t * dy - y) - p.radius - body_radius >= w.start.clearance + 1e-9;
      };
      // Neighbours through a hash of min_centre cells: the same candidates and the same test as
      // comparing with every peg placed (so the same fields), without the quadratic cost.
      std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
      auto cell_of = [&](double v, double origin) {
        return static_cast<std::int64_t>(std::floor((v - origin) / min_centre));
      };
      auto key = [](std::int64_t cx, std::int64_t cy) { return cx * 4000003 + cy; };
      // A field that cannot be filled (the region full at this gap) stops after a run of
      // kMaxRejectedInARow candidates refused in a row, and any field after kMaxPegTries: the
      // shipped fields fill long before either (at most ~1e4 candidates), so they are as before.
      constexpr std::size_t kMaxRejectedInARow = 20000, kMaxPegTries = 1000000;
      std::size_t rejected_in_a_row = 0;
      for (std::size_t tries = 0; out.size() < wanted && tries < std::min(wanted * 200, kMaxPegTries) &&
                                  rejected_in_a_row < kMaxRejectedInARow;
           ++tries) {
        const double x = ux(rng), y = uy(rng);
        bool ok = clear_of_start(x, y);
        const std::int64_t cx = cell_of(x, p.region.x_min), cy = cell_of(y, p.region.y_min);
        for (std::int64_t i = cx - 1; ok && i <= cx + 1; ++i)
          for (std::int64_t j = cy - 1; ok && j <= cy + 1; ++j)
            if (const auto it = cells.find(key(i, j)); it != cells.end())
              for (std::size_t k : it->second) ok &= std::hypot(out[k].x - x, out[k].y - y) >= min_centre;
        rejected_in_a_row = ok ? 0 : rejected_in_a_row + 1;
        if (ok) {
          cells[key(cx, cy)].push_back(out.size());
          out.push_back({x, y, p.height / 2, 0, 0, 0, p.radius, 0, 0, 0});
        }
      }
    }
  } else if (w.terrain == Terrain::kRockPile) {
    const auto& k = w.rocks;
    std::uniform_real_distribution<double> ux(k.region.x_min, k.region.x_max), uy(k.region.y_min, k.region.y_max),
        us(k.size_min, k.size_max), ua(-M_PI, M_PI), ut(-0.4, 0.4), uh(-k.pile_height, 0.0);
    for (int i = 0; i < k.count; ++i) {
      Obstacle o;
      o.x = ux(rng);
      o.y = uy(rng);
      o.sx = us(rng);
      o.sy = us(rng);
      o.sz = us(rng);
      o.yaw = ua(rng);
      o.pitch = ut(rng);
      o.roll = ut(rng);
      o.z = o.sz / 2 + uh(rng);  // partly sunk into the ground
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace snake_dc::sim
