// frontmesh core: the 2D vector type, bounding boxes, source locations and the error hierarchy.
//
// Every other module depends on this header and on nothing above it. Errors are exceptions of a
// small hierarchy; each carries a message that names the entity, the value and the place, and,
// where the error comes from an input file, the location `FILE:LINE:COL`. The command line maps
// InputError (and its subclasses) to exit code 2 and MeshingError to exit code 1.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace frontmesh {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  constexpr Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  constexpr Vec2& operator*=(double s) { x *= s; y *= s; return *this; }
  constexpr bool operator==(const Vec2&) const = default;
};

constexpr Vec2 operator*(double s, Vec2 v) { return {s * v.x, s * v.y}; }
constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
// z component of the 3D cross product (a, 0) x (b, 0). Not robust: use predicates.h for signs.
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
constexpr double norm2(Vec2 a) { return dot(a, a); }
// sqrt(x^2 + y^2) directly, not std::hypot (several times slower): coordinates are far from
// the overflow range (the exact predicates require |x| < 1e76 anyway).
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }
constexpr Vec2 perp_left(Vec2 a) { return {-a.y, a.x}; }  // a rotated by +90 degrees
inline bool is_finite(Vec2 a) { return std::isfinite(a.x) && std::isfinite(a.y); }

struct BBox {
  Vec2 lo{INFINITY, INFINITY};
  Vec2 hi{-INFINITY, -INFINITY};

  // A NaN coordinate is skipped, as std::fmin/fmax would; comparisons instead of those calls,
  // which g++ does not inline without -ffast-math (a library call per coordinate).
  void add(Vec2 p) {
    lo = {p.x < lo.x ? p.x : lo.x, p.y < lo.y ? p.y : lo.y};
    hi = {p.x > hi.x ? p.x : hi.x, p.y > hi.y ? p.y : hi.y};
  }
  void add(const BBox& b) { add(b.lo); add(b.hi); }
  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y); }
  double width() const { return hi.x - lo.x; }
  double height() const { return hi.y - lo.y; }
  double diagonal() const { return empty() ? 0.0 : std::hypot(width(), height()); }
  bool contains(Vec2 p) const { return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y; }
  bool overlaps(const BBox& b) const {
    return !(b.lo.x > hi.x || b.hi.x < lo.x || b.lo.y > hi.y || b.hi.y < lo.y);
  }
};

// Where in an input file something was written. line and column count from 1; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  bool known() const { return !file.empty(); }
  // "FILE:LINE:COL" (or "FILE:LINE", or "FILE") for error messages.
  std::string str() const;
};

// Base of every error frontmesh throws on purpose.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// The input is wrong: the command line maps these to exit code 2. When a location is known,
// what() is "FILE:LINE:COL: error: MESSAGE"; message() is the bare MESSAGE.
class InputError : public Error {
 public:
  InputError(const std::string& message, SourceLocation where = {});
  const std::string& message() const { return message_; }
  const SourceLocation& where() const { return where_; }

 private:
  std::string message_;
  SourceLocation where_;
};

class ParseError : public InputError {  // the text of a .geo/.poly file or an expression
 public:
  using InputError::InputError;
};

class InvalidGeometry : public InputError {  // open loops, crossings, missing ids, ...
 public:
  using InputError::InputError;
};

class InvalidSizeField : public InputError {  // rho <= 0, NaN, infinite, bad field options
 public:
  using InputError::InputError;
};

class UsageError : public InputError {  // a bad command-line option or value
 public:
  using InputError::InputError;
};

class LimitExceeded : public InputError {  // the mesh would exceed --max-elements or memory
 public:
  using InputError::InputError;
};

class IoError : public InputError {  // unreadable or unwritable files
 public:
  using InputError::InputError;
};

// Meshing itself failed (exit code 1); the message says where and why.
class MeshingError : public Error {
 public:
  using Error::Error;
};

// --time-limit reached (exit code 1).
class TimeLimitExceeded : public MeshingError {
 public:
  using MeshingError::MeshingError;
};

// An invariant of ours is broken: a bug. Thrown by FRONTMESH_ASSERT in all build types.
class InternalError : public Error {
 public:
  using Error::Error;
};

[[noreturn]] void internal_error(const char* condition, const char* file, int line);

// What a long run reports as it goes (--progress on a terminal): the stage and a count of what
// it has done so far (points placed, triangles formed, vertices smoothed).
struct Progress {
  const char* stage = "";
  std::size_t done = 0;
  double seconds = 0.0;  // since the run started
};

// Watches a whole run: a wall-clock limit (--time-limit) and a progress callback. Stages call
// poll() in their loops; it looks at the clock only every few thousand calls, then throws
// TimeLimitExceeded (naming the stage) once the limit has passed, and hands the callback the
// stage and count at most every 0.2 s. A default-constructed RunMonitor does nothing.
class RunMonitor {
 public:
  RunMonitor() = default;
  RunMonitor(double time_limit_seconds, std::function<void(const Progress&)> progress);
  void poll(const char* stage, std::size_t done = 0) const {
    if (active_ && --countdown_ <= 0) check(stage, done);
  }
  void check(const char* stage, std::size_t done = 0) const;  // looks at the clock now
  // The same clock and time limit, without progress reports (for worker threads: a monitor is
  // not shared between threads, each has its own copy).
  RunMonitor without_progress() const {
    RunMonitor copy = *this;
    copy.progress_ = nullptr;
    copy.active_ = limit_ > 0.0;
    return copy;
  }

 private:
  bool active_ = false;
  double limit_ = 0.0;  // seconds; 0 = none
  std::int64_t start_ns_ = 0, end_ns_ = 0;
  mutable std::int64_t next_report_ns_ = 0;
  std::function<void(const Progress&)> progress_;
  mutable int countdown_ = 0;
};

}  // namespace frontmesh

// Invariant checks that stay on in release builds (they guard the "never write an invalid mesh"
// promise); cheap ones only in hot loops.
#define FRONTMESH_ASSERT(condition) \
  ((condition) ? static_cast<void>(0) : ::frontmesh::internal_error(#condition, __FILE__, __LINE__))
