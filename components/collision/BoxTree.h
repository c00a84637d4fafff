#pragma once
/// The bounding boxes of a set of primitives in Bullet's dynamic AABB tree
/// (btDbvt, libbullet-dev: the tree Bullet's own broad phase uses), and the
/// pairs of overlapping boxes of two trees, or of one tree with itself.
///
/// The tree keeps each leaf's box grown by a margin and re-inserts a leaf
/// only when its exact box leaves the grown one, so that a tree followed
/// along a Newton solve allocates nothing after its first build. The
/// overlaps are those of the grown boxes: a superset of the exact ones,
/// which callers filter by exact distance. Pairs are returned sorted, so
/// that sums over them do not depend on the tree's history.

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "framework/math/Types.h"

namespace flexgraph::collision {

struct Box {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();

    void grow(double amount) {
        lo.array() -= amount;
        hi.array() += amount;
    }
    /// The smallest box holding this and `other`.
    void merge(const Box& other) {
        lo = lo.cwiseMin(other.lo);
        hi = hi.cwiseMax(other.hi);
    }
    bool overlaps(const Box& other) const {
        return (lo.array() <= other.hi.array()).all() && (other.lo.array() <= hi.array()).all();
    }
};

using IndexPair = std::pair<int, int>;

/// The most pairs one query returns (128 MiB of them): more means the boxes
/// are far larger than the primitives (a contact distance out of scale with
/// the mesh), and a query throws std::length_error instead of exhausting
/// memory.
inline constexpr std::size_t maxOverlapPairs = std::size_t{1} << 24;

class BoxTree {
public:
    /// `margin` (m): how far beyond its exact box a leaf's box reaches.
    explicit BoxTree(double margin = 0);
    ~BoxTree();
    BoxTree(const BoxTree&) = delete;
    BoxTree& operator=(const BoxTree&) = delete;

    /// Sets the boxes: leaf i holds boxes[i]. The first call (or a call
    /// with another count) builds the tree; later calls move the leaves
    /// whose box left their grown box.
    void assign(const std::vector<Box>& boxes);
    int size() const;

    /// Appends the pairs (i, j), i a leaf of this tree and j of `other`,
    /// whose boxes overlap; sorted. Throws std::length_error past maxOverlapPairs.
    void overlaps(BoxTree& other, std::vector<IndexPair>& out);
    /// Appends the pairs (i, j), i < j, of this tree's overlapping boxes;
    /// sorted. Throws std::length_error past maxOverlapPairs.
    void selfOverlaps(std::vector<IndexPair>& out);
    /// Replaces `out` by the leaves whose (grown) boxes the segment from
    /// `from` to `to` crosses (btDbvt's ray test); sorted.
    void rayCandidates(const Vec3& from, const Vec3& to, std::vector<int>& out) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace flexgraph::collision
