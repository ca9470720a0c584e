#pragma once
// Joint hierarchy: names, parents and children.
//
// RawSkeleton is the editable form importers and generators fill in; buildSkeleton()
// validates it into an immutable, move-only Skeleton. Joint i is addressed by its index
// everywhere (influences, poses, animations), so the index order of the raw form is kept.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/report.h"

namespace core {

// Largest joint count any reader or builder accepts (joint indices fit in 16 bits).
inline constexpr int kMaxJoints = 65535;

struct RawSkeleton {
    std::vector<std::string> names;  // one per joint; unique, non-empty, no whitespace or '#'
    std::vector<int> parents;        // one per joint; -1 for a root, else 0..size-1
};

class Skeleton {
public:
    Skeleton() = default;
    Skeleton(const Skeleton&) = delete;
    Skeleton& operator=(const Skeleton&) = delete;
    Skeleton(Skeleton&&) noexcept = default;
    Skeleton& operator=(Skeleton&&) noexcept = default;

    int jointCount() const { return static_cast<int>(m_names.size()); }
    const std::string& name(int joint) const;
    int parent(int joint) const;  // -1 for a root
    std::span<const int> children(int joint) const;
    std::span<const int> roots() const { return m_roots; }
    // Joints ordered so that every parent comes before its children (depth first, in index
    // order among siblings). Forward kinematics walks this order.
    std::span<const int> topologicalOrder() const { return m_order; }
    std::span<const int> parents() const { return m_parents; }
    std::span<const std::string> names() const { return m_names; }
    // Index of the joint with this exact name, or -1.
    int findJoint(std::string_view name) const;
    // Number of joints between `joint` and its root (0 for a root).
    int depth(int joint) const;
    // An editable copy (for converting and re-building).
    RawSkeleton toRaw() const;
    // True when the skeleton came from joint indices alone, without a .skeleton file.
    bool isFlat() const { return m_flat; }

private:
    friend std::optional<Skeleton> buildSkeleton(const RawSkeleton&, Report&, const std::string&);
    friend Skeleton flatSkeleton(int);

    std::vector<std::string> m_names;
    std::vector<int> m_parents;
    std::vector<int> m_childOffsets;  // jointCount + 1 entries into m_children
    std::vector<int> m_children;
    std::vector<int> m_roots;
    std::vector<int> m_order;
    bool m_flat = false;
};

// Validates `raw` and builds the runtime skeleton. Errors (reported with `file`, line 0
// unless the message names the joint): size mismatch, empty or duplicate names, names with
// whitespace or '#', a parent out of range, a cycle, more than kMaxJoints joints, no joint.
// Returns nullopt when any error was reported.
std::optional<Skeleton> buildSkeleton(const RawSkeleton& raw, Report& report,
                                      const std::string& file = {});

// `jointCount` roots named "joint_0", "joint_1", … (the seed format has no hierarchy).
// jointCount must be in 1..kMaxJoints.
Skeleton flatSkeleton(int jointCount);

}  // namespace core
