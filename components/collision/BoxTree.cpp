/// BoxTree on btDbvt: see BoxTree.h.

#include "components/collision/BoxTree.h"

#include <BulletCollision/BroadphaseCollision/btDbvt.h>
#include <algorithm>
#include <stdexcept>
#include <string>

static_assert(sizeof(btScalar) == sizeof(double), "Bullet must be built and used with BT_USE_DOUBLE_PRECISION");

namespace flexgraph::collision {

namespace {

btDbvtVolume volumeOf(const Box& b) {
    return btDbvtVolume::FromMM(btVector3(b.lo.x(), b.lo.y(), b.lo.z()), btVector3(b.hi.x(), b.hi.y(), b.hi.z()));
}

bool contains(const btDbvtVolume& outer, const Box& inner) {
    const btVector3& lo = outer.Mins();
    const btVector3& hi = outer.Maxs();
    for (int k = 0; k < 3; ++k)
        if (inner.lo[k] < lo[k] || inner.hi[k] > hi[k])
            return false;
    return true;
}

/// Collects leaf pairs; `swap` when the first tree's leaves come second.
/// Past the limit it stops storing (no exception crosses Bullet's traversal)
/// and the query throws once the traversal is over.
struct PairCollector : btDbvt::ICollide {
    std::vector<IndexPair>* out = nullptr;
    std::size_t limit = 0; ///< the size out may reach
    bool ordered = false;  ///< self overlaps: store (min, max)
    bool overflow = false;
    void Process(const btDbvtNode* a, const btDbvtNode* b) override {
        if (out->size() >= limit) {
            overflow = true;
            return;
        }
        int i = a->dataAsInt, j = b->dataAsInt;
        if (ordered && i > j)
            std::swap(i, j);
        out->emplace_back(i, j);
    }
    void check() const {
        if (overflow)
            throw std::length_error("more than " + std::to_string(maxOverlapPairs) +
                                    " candidate pairs in one query: the contact or alarm distance is far larger "
                                    "than the primitives");
    }
};

struct LeafCollector : btDbvt::ICollide {
    std::vector<int>* out = nullptr;
    void Process(const btDbvtNode* leaf) override { out->push_back(leaf->dataAsInt); }
};

} // namespace

struct BoxTree::Impl {
    double margin = 0;
    btDbvt tree;
    std::vector<btDbvtNode*> leaves;
};

BoxTree::BoxTree(double margin)
    : impl_(std::make_unique<Impl>()) {
    impl_->margin = margin;
}

BoxTree::~BoxTree() = default;

int BoxTree::size() const {
    return static_cast<int>(impl_->leaves.size());
}

void BoxTree::assign(const std::vector<Box>& boxes) {
    Impl& m = *impl_;
    if (boxes.size() != m.leaves.size()) {
        m.tree.clear();
        m.leaves.clear();
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            Box grown = boxes[i];
            grown.grow(m.margin);
            btDbvtNode* leaf = m.tree.insert(volumeOf(grown), nullptr);
            leaf->dataAsInt = static_cast<int>(i);
            m.leaves.push_back(leaf);
        }
        return;
    }
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (contains(m.leaves[i]->volume, boxes[i]))
            continue;
        Box grown = boxes[i];
        grown.grow(m.margin);
        btDbvtVolume volume = volumeOf(grown);
        m.tree.update(m.leaves[i], volume); // re-inserts the leaf; its data stays
    }
}

void BoxTree::overlaps(BoxTree& other, std::vector<IndexPair>& out) {
    const std::size_t first = out.size();
    PairCollector collect;
    collect.out = &out;
    collect.limit = first + maxOverlapPairs;
    impl_->tree.collideTTpersistentStack(impl_->tree.m_root, other.impl_->tree.m_root, collect);
    collect.check();
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

void BoxTree::selfOverlaps(std::vector<IndexPair>& out) {
    const std::size_t first = out.size();
    PairCollector collect;
    collect.out = &out;
    collect.ordered = true;
    collect.limit = first + maxOverlapPairs;
    impl_->tree.collideTTpersistentStack(impl_->tree.m_root, impl_->tree.m_root, collect);
    collect.check();
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

void BoxTree::rayCandidates(const Vec3& from, const Vec3& to, std::vector<int>& out) const {
    out.clear();
    LeafCollector collect;
    collect.out = &out;
    btDbvt::rayTest(impl_->tree.m_root, btVector3(from.x(), from.y(), from.z()), btVector3(to.x(), to.y(), to.z()),
                    collect);
    std::sort(out.begin(), out.end());
}

} // namespace flexgraph::collision
