// The front shared by stage (2), point placement, and stage (3), the frontal Delaunay
// triangulation (private to the library).
//
// The front is a set of directed segments a -> b with the unmeshed region on their left; it
// starts as the boundary (outer loop counter-clockwise, holes clockwise) and shrinks as triangles
// are formed. Forming triangle (a, b, q) over segment a -> b replaces it by a -> q and q -> b,
// each of which cancels against its reverse if that is on the front:
//
//              q                          q
//             / \                        / \               (a -> b leaves the front; a new
//   front    /   \    becomes   a -> q  /   \  q -> b       segment whose reverse is on the
//   ------- a --> b -------    ------- a     b -------     front closes it instead)
//
// Per point, the outgoing and incoming front segments are kept in intrusive lists; the points
// with front segments ("active" points) and the live segments are in a QuadIndex. The queue of
// segments to work on follows the strategy: heap (smallest first), fifo, or random (seeded).
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "front/spatial_index.h"
#include "frontmesh/front.h"
#include "frontmesh/heap.h"

namespace frontmesh {

// Which points FrontState keeps in the index: stage (2) looks only at points on the front
// ("active"); stage (3) at every point not yet closed in (it inserts them all itself first, and a
// point leaves the index when its last front segment goes).
enum class PointIndexing { active, until_closed };

class FrontState {
 public:
  FrontState(std::vector<Vec2>& points, QuadIndex& index, Strategy strategy, std::uint64_t seed,
             PointIndexing indexing = PointIndexing::active);

  // A point that joined the mesh (its id is its index in `points`).
  void point_added(std::uint32_t p);

  // Adds segment a -> b, or removes b -> a if that is on the front. Returns the new segment's id
  // or kNone if it cancelled.
  std::uint32_t add_or_cancel(std::uint32_t a, std::uint32_t b);
  // Adds a -> b unconditionally (initial boundary).
  std::uint32_t add(std::uint32_t a, std::uint32_t b);
  void remove(std::uint32_t s);

  // The live segment a -> b, or kNone.
  std::uint32_t find(std::uint32_t a, std::uint32_t b) const;

  // The next segment to work on (kNone when the queue is empty).
  std::uint32_t next();
  // Puts a live segment back in the queue with a larger key (after a failed attempt).
  void defer(std::uint32_t s, double penalty);
  // Counts a failed attempt at live segment s and returns the attempts so far (up to 255); a
  // new segment, also one that takes a removed segment's id, starts at 0.
  int failed_attempt(std::uint32_t s) {
    if (attempts_[s] < 255) ++attempts_[s];
    return attempts_[s];
  }

  bool alive(std::uint32_t s) const { return alive_[s] != 0; }
  std::uint32_t a(std::uint32_t s) const { return a_[s]; }
  std::uint32_t b(std::uint32_t s) const { return b_[s]; }
  std::size_t live_count() const { return live_; }
  std::uint32_t degree(std::uint32_t p) const { return p < degree_.size() ? degree_[p] : 0; }
  // Ids are below this. A removed segment's id is given to a later one (except with fifo).
  std::size_t segment_capacity() const { return a_.size(); }

  // Every live segment's id, in increasing order (for the end of stage 2 and tests).
  std::vector<std::uint32_t> live_segments() const;

 private:
  void enqueue(std::uint32_t s, double key);
  void link(std::uint32_t s);
  void unlink(std::uint32_t s);
  void grow_points(std::uint32_t p);

  std::vector<Vec2>& points_;
  QuadIndex& index_;
  Strategy strategy_;
  PointIndexing indexing_;
  std::mt19937_64 random_;

  std::vector<std::uint32_t> a_, b_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::uint8_t> attempts_;               // failed attempts, per segment
  std::vector<std::uint32_t> out_next_, in_next_;    // per segment
  std::vector<std::uint32_t> out_head_, in_head_;    // per point
  std::vector<std::uint32_t> degree_;                // live segments touching each point
  std::vector<std::uint32_t> free_;                  // ids of removed segments, reused last first
  std::size_t live_ = 0;

  SegmentHeap heap_;                     // Strategy::heap
  std::deque<std::uint32_t> fifo_;       // Strategy::fifo (lazy: dead ids are skipped)
  std::vector<std::uint32_t> bag_;       // Strategy::random: queued ids, swap-removed
  std::vector<std::uint32_t> bag_slot_;  // position in bag_ per segment, kNone if absent
};

}  // namespace frontmesh
