// FrontState. See front_state.h.
#include "front/front_state.h"

#include <algorithm>

namespace frontmesh {

FrontState::FrontState(std::vector<Vec2>& points, QuadIndex& index, Strategy strategy, std::uint64_t seed,
                       PointIndexing indexing)
    : points_(points), index_(index), strategy_(strategy), indexing_(indexing), random_(seed) {
  grow_points(static_cast<std::uint32_t>(points.size()));
}

void FrontState::grow_points(std::uint32_t p) {
  if (p >= out_head_.size()) {
    std::size_t n = std::max<std::size_t>(p + 1, out_head_.size() * 2);
    out_head_.resize(n, kNone);
    in_head_.resize(n, kNone);
    degree_.resize(n, 0);
  }
}

void FrontState::point_added(std::uint32_t p) { grow_points(p); }

void FrontState::link(std::uint32_t s) {
  std::uint32_t a = a_[s], b = b_[s];
  grow_points(std::max(a, b));
  out_next_[s] = out_head_[a];
  out_head_[a] = s;
  in_next_[s] = in_head_[b];
  in_head_[b] = s;
  if (degree_[a]++ == 0 && indexing_ == PointIndexing::active) index_.insert_point(a, points_[a]);
  if (degree_[b]++ == 0 && indexing_ == PointIndexing::active) index_.insert_point(b, points_[b]);
  index_.insert_segment(s, points_[a], points_[b]);
}

void FrontState::unlink(std::uint32_t s) {
  std::uint32_t a = a_[s], b = b_[s];
  for (std::uint32_t* link = &out_head_[a]; *link != kNone; link = &out_next_[*link]) {
    if (*link == s) {
      *link = out_next_[s];
      break;
    }
  }
  for (std::uint32_t* link = &in_head_[b]; *link != kNone; link = &in_next_[*link]) {
    if (*link == s) {
      *link = in_next_[s];
      break;
    }
  }
  if (--degree_[a] == 0) index_.remove_point(a);
  if (--degree_[b] == 0) index_.remove_point(b);
  index_.remove_segment(s);
}

std::uint32_t FrontState::find(std::uint32_t a, std::uint32_t b) const {
  if (a >= out_head_.size()) return kNone;
  for (std::uint32_t s = out_head_[a]; s != kNone; s = out_next_[s]) {
    if (b_[s] == b) return s;
  }
  return kNone;
}

std::uint32_t FrontState::add(std::uint32_t a, std::uint32_t b) {
  std::uint32_t s;
  if (!free_.empty()) {
    s = free_.back();
    free_.pop_back();
    a_[s] = a;
    b_[s] = b;
    alive_[s] = 1;
    attempts_[s] = 0;
    out_next_[s] = in_next_[s] = bag_slot_[s] = kNone;
  } else {
    s = static_cast<std::uint32_t>(a_.size());
    a_.push_back(a);
    b_.push_back(b);
    alive_.push_back(1);
    attempts_.push_back(0);
    out_next_.push_back(kNone);
    in_next_.push_back(kNone);
    bag_slot_.push_back(kNone);
  }
  link(s);
  ++live_;
  enqueue(s, distance(points_[a], points_[b]));
  return s;
}

std::uint32_t FrontState::add_or_cancel(std::uint32_t a, std::uint32_t b) {
  std::uint32_t reverse = find(b, a);
  if (reverse != kNone) {
    remove(reverse);
    return kNone;
  }
  return add(a, b);
}

void FrontState::remove(std::uint32_t s) {
  FRONTMESH_ASSERT(alive_[s]);
  alive_[s] = 0;
  unlink(s);
  --live_;
  switch (strategy_) {
    case Strategy::heap:
      if (heap_.contains(s)) heap_.erase(s);
      break;
    case Strategy::random:
      if (bag_slot_[s] != kNone) {
        std::uint32_t slot = bag_slot_[s], last = bag_.back();
        bag_[slot] = last;
        bag_slot_[last] = slot;
        bag_.pop_back();
        bag_slot_[s] = kNone;
      }
      break;
    case Strategy::fifo: break;  // skipped lazily
  }
  // The id is taken again by a later segment, so the per-segment arrays stay as long as the
  // front, not as the number of segments ever made. (Not with fifo, whose queue may still hold
  // the dead id.)
  if (strategy_ != Strategy::fifo) free_.push_back(s);
}

void FrontState::enqueue(std::uint32_t s, double key) {
  switch (strategy_) {
    case Strategy::heap: heap_.push(s, key); break;
    case Strategy::fifo: fifo_.push_back(s); break;
    case Strategy::random:
      bag_slot_[s] = static_cast<std::uint32_t>(bag_.size());
      bag_.push_back(s);
      break;
  }
}

std::uint32_t FrontState::next() {
  switch (strategy_) {
    case Strategy::heap:
      return heap_.empty() ? kNone : heap_.pop();
    case Strategy::fifo:
      while (!fifo_.empty()) {
        std::uint32_t s = fifo_.front();
        fifo_.pop_front();
        if (alive_[s]) return s;
      }
      return kNone;
    case Strategy::random: {
      if (bag_.empty()) return kNone;
      std::uint32_t slot = static_cast<std::uint32_t>(random_() % bag_.size());
      std::uint32_t s = bag_[slot], last = bag_.back();
      bag_[slot] = last;
      bag_slot_[last] = slot;
      bag_.pop_back();
      bag_slot_[s] = kNone;
      return s;
    }
  }
  return kNone;
}

void FrontState::defer(std::uint32_t s, double penalty) {
  FRONTMESH_ASSERT(alive_[s]);
  enqueue(s, distance(points_[a_[s]], points_[b_[s]]) * penalty);
}

std::vector<std::uint32_t> FrontState::live_segments() const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t s = 0; s < a_.size(); ++s) {
    if (alive_[s]) out.push_back(s);
  }
  return out;
}

}  // namespace frontmesh
