// Skeleton building: validation (names, parent range, cycles) and the derived tables
// (children in CSR form, roots, a parents-first depth-first order).
#include "core/skeleton.h"

#include <unordered_map>

#include "core/assert.h"
#include "core/internal/validation.h"

#include "core/internal/utf8.h"

namespace core {

namespace {

bool validName(const std::string& name) {
    for (char c : name)
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '#') return false;
    return !name.empty();
}

std::string jointLabel(const RawSkeleton& raw, size_t i) {
    return "joint " + std::to_string(i) + " '" + raw.names[i] + "'";
}

// Reports every problem except cycles; false when there was one.
bool checkJoints(const RawSkeleton& raw, Report& report, const std::string& file) {
    const size_t n = raw.names.size();
    if (n != raw.parents.size()) {
        report.error(file, 0,
                     "skeleton has " + std::to_string(n) + " names but " +
                         std::to_string(raw.parents.size()) + " parents");
        return false;
    }
    if (n == 0) {
        report.error(file, 0, "skeleton has no joint");
        return false;
    }
    if (n > static_cast<size_t>(kMaxJoints)) {
        report.error(file, 0,
                     "skeleton has " + std::to_string(n) + " joints, more than " +
                         std::to_string(kMaxJoints));
        return false;
    }
    bool ok = true;
    std::unordered_map<std::string_view, size_t> seen;
    seen.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        if (!validName(raw.names[i])) {
            report.error(
                file, 0,
                jointLabel(raw, i) + ": a name must be non-empty, without whitespace or '#'");
            ok = false;
        } else if (auto [it, fresh] = seen.emplace(raw.names[i], i); !fresh) {
            report.error(file, 0,
                         jointLabel(raw, i) + ": duplicate name (also joint " +
                             std::to_string(it->second) + ")");
            ok = false;
        }
        const int p = raw.parents[i];
        if (p < -1 || p >= static_cast<int>(n)) {
            report.error(file, 0,
                         jointLabel(raw, i) + ": parent " + std::to_string(p) + " outside -1.." +
                             std::to_string(n - 1));
            ok = false;
        }
    }
    return ok;
}

}  // namespace

std::optional<Skeleton> buildSkeleton(const RawSkeleton& input, Report& report,
                                      const std::string& file) {
    // Names reach JSON and reports: ill-formed UTF-8 becomes U+FFFD (a warning each), before
    // the uniqueness check sees them.
    RawSkeleton raw = input;
    for (size_t i = 0; i < raw.names.size(); ++i)
        internal::sanitizeName(raw.names[i], "joint " + std::to_string(i), report, file);
    if (!checkJoints(raw, report, file)) return std::nullopt;
    if (const int j = internal::findCycleJoint(raw.parents); j >= 0) {
        report.error(file, 0, internal::describeCycle(raw.parents, raw.names, j));
        return std::nullopt;
    }
    const int n = static_cast<int>(raw.names.size());
    Skeleton s;
    s.m_names = raw.names;
    s.m_parents = raw.parents;
    // Children in CSR form: count, prefix-sum, fill (index order among siblings kept).
    s.m_childOffsets.assign(static_cast<size_t>(n) + 1, 0);
    for (int p : raw.parents)
        if (p >= 0) ++s.m_childOffsets[static_cast<size_t>(p) + 1];
    for (int i = 0; i < n; ++i) s.m_childOffsets[i + 1] += s.m_childOffsets[i];
    s.m_children.resize(static_cast<size_t>(s.m_childOffsets[n]));
    std::vector<int> fill(s.m_childOffsets.begin(), s.m_childOffsets.end() - 1);
    for (int i = 0; i < n; ++i) {
        const int p = raw.parents[static_cast<size_t>(i)];
        if (p >= 0)
            s.m_children[static_cast<size_t>(fill[static_cast<size_t>(p)]++)] = i;
        else
            s.m_roots.push_back(i);
    }
    // Depth-first pre-order with an explicit stack: a 65535-joint chain must not recurse.
    s.m_order.reserve(static_cast<size_t>(n));
    std::vector<int> stack(s.m_roots.rbegin(), s.m_roots.rend());
    while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        s.m_order.push_back(j);
        const std::span<const int> kids = s.children(j);
        for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back(*it);
    }
    return s;
}

Skeleton flatSkeleton(int jointCount) {
    SKIN_ASSERT(jointCount >= 1 && jointCount <= kMaxJoints,
                "core::flatSkeleton(): joint count outside 1..kMaxJoints");
    Skeleton s;
    const auto n = static_cast<size_t>(jointCount);
    s.m_names.reserve(n);
    for (int i = 0; i < jointCount; ++i) s.m_names.push_back("joint_" + std::to_string(i));
    s.m_parents.assign(n, -1);
    s.m_childOffsets.assign(n + 1, 0);
    s.m_roots.resize(n);
    for (int i = 0; i < jointCount; ++i) s.m_roots[static_cast<size_t>(i)] = i;
    s.m_order = s.m_roots;
    s.m_flat = true;
    return s;
}

const std::string& Skeleton::name(int joint) const {
    SKIN_ASSERT(joint >= 0 && joint < jointCount(), "core::Skeleton::name(): joint out of range");
    return m_names[static_cast<size_t>(joint)];
}

int Skeleton::parent(int joint) const {
    SKIN_ASSERT(joint >= 0 && joint < jointCount(), "core::Skeleton::parent(): joint out of range");
    return m_parents[static_cast<size_t>(joint)];
}

std::span<const int> Skeleton::children(int joint) const {
    SKIN_ASSERT(joint >= 0 && joint < jointCount(),
                "core::Skeleton::children(): joint out of range");
    const auto begin = static_cast<size_t>(m_childOffsets[static_cast<size_t>(joint)]);
    const auto end = static_cast<size_t>(m_childOffsets[static_cast<size_t>(joint) + 1]);
    return std::span<const int>(m_children).subspan(begin, end - begin);
}

int Skeleton::findJoint(std::string_view name) const {
    for (size_t i = 0; i < m_names.size(); ++i)
        if (m_names[i] == name) return static_cast<int>(i);
    return -1;
}

int Skeleton::depth(int joint) const {
    SKIN_ASSERT(joint >= 0 && joint < jointCount(), "core::Skeleton::depth(): joint out of range");
    int d = 0;
    for (int p = m_parents[static_cast<size_t>(joint)]; p >= 0;
         p = m_parents[static_cast<size_t>(p)])
        ++d;
    return d;
}

RawSkeleton Skeleton::toRaw() const {
    return RawSkeleton{m_names, m_parents};
}

}  // namespace core
