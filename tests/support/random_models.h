// Random valid models for the property tests (tests/property/) and the mesh fuzzer (fuzz/).
//
// random_model() draws a small model from a source of choices: a seeded SplitMix64 generator
// (the same sequence on every platform, so a seed is a reproducer) or the bytes of a fuzz input.
// A model is one plane surface:
//  - the outer loop is a star-shaped polygon (random angles and radii around the origin) or a
//    random polygon made simple by 2-opt moves (reversing the path between two crossing edges
//    shortens the perimeter, so the untangling ends); each of its edges is a Line, a Circle arc,
//    a clamped BSpline or a Catmull-Rom Spline bulging a little to either side;
//  - 0-3 holes: circles of 3 or 4 arcs, small star polygons, periodic BSplines, each inside a
//    disk that lies strictly inside the outer loop and apart from the other holes' disks;
//  - a size field: constant, linear, radial, 10:1 or 100:1 gradients, a discontinuous step, a
//    smooth wave (MathEval background fields), or point sizes (lc) extended from the boundary;
//    scaled so the predicted triangle count lands in [target_min, target_max] (up to three
//    times more when `coarse_safe` has to shrink the size);
//  - optionally the whole model scaled and shifted (2^k, 10^k, offsets up to 1e6 times its size);
//  - mesh options: strategy, seed, triangulator, smoothing sweeps.
// Validity is established independently of validate(): every curve is sampled (Curve::eval) and
// the sampled loops must be simple and keep a clearance between curves that are not neighbours.
// With `coarse_safe` the size is also made small enough that the chords of the boundary
// discretization cannot cross another curve: for every pair of curves that are not neighbours,
// the chord deviations kappa L^2 / 8 (L the longest segment the size allows, kappa the largest
// curvature) add up to less than half their clearance.
//
// Invariants of the result (with ensure_valid): the model has one surface whose loops are simple
// and apart, every size value is positive and finite over the domain, and `geo` is a .geo text
// that reads back into the same model (coordinates printed with 17 significant digits).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "frontmesh/geometry.h"
#include "frontmesh/mesher.h"

namespace frontmesh::testing {

// Where the random choices come from.
class Choices {
 public:
  virtual ~Choices() = default;
  virtual double unit() = 0;                       // in [0, 1)
  virtual std::uint32_t below(std::uint32_t n) = 0;  // in [0, n), n >= 1
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  int integer(int lo, int hi) {  // lo..hi inclusive
    return lo + static_cast<int>(below(static_cast<std::uint32_t>(hi - lo + 1)));
  }
  bool chance(double p) { return unit() < p; }
};

// SplitMix64 (Steele, Lea, Flood 2014): 64 bits per draw, fully specified, so the same seed
// gives the same model everywhere.
class SeededChoices final : public Choices {
 public:
  explicit SeededChoices(std::uint64_t seed) : state_(seed) {}
  double unit() override;
  std::uint32_t below(std::uint32_t n) override;

 private:
  std::uint64_t next();
  std::uint64_t state_;
};

// The bytes of a fuzz input: two bytes per unit(), one per below() when n <= 256 (two
// otherwise); zeros once the bytes are used up, so every input gives a model.
class ByteChoices final : public Choices {
 public:
  ByteChoices(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  double unit() override;
  std::uint32_t below(std::uint32_t n) override;

 private:
  std::uint32_t byte();
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

struct RandomModelOptions {
  double target_min = 40;    // predicted triangles (integral of dA / (sqrt(3)/4 rho^2))
  double target_max = 300;
  int max_holes = 3;
  bool ensure_valid = true;  // retry draws until the sampled loops are simple and apart
  bool coarse_safe = true;   // size small enough that boundary chords cannot cross (see above)
  bool vary_scale = true;    // scale and shift the model now and then
  bool vary_options = true;  // draw strategy, triangulator and smoothing; else the defaults
  // Linear sizes held constant outside the model's box (1 + (k-1) min(1, max(0, t))); without
  // it they fall to zero (and below) just outside the box, which the front's quadtree samples.
  bool clamp_linear_sizes = true;
};

struct RandomModel {
  Model model;
  Options options;          // the drawn mesh options (max_elements and time_limit left default)
  std::string description;  // one line: what was drawn
  std::string geo;          // the model as .geo text, a reproducer for the command line
};

RandomModel random_model(std::uint64_t seed, const RandomModelOptions& options = {});
RandomModel random_model(Choices& choices, const RandomModelOptions& options = {});

// The model as .geo text: points (17 significant digits, lc), curves, loops, surfaces, physical
// groups, MathEval fields, the background field and the Mesh.MeshSize* options that differ from
// the defaults. Field types other than MathEval are written with their numeric and string options.
std::string model_to_geo(const Model& model);

// The command line of the options (for a reproducer): "--strategy random --seed 3 ...".
std::string options_to_arguments(const Options& options);

}  // namespace frontmesh::testing
