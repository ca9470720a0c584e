// .skeleton reader and writer; the format is specified in docs/formats.md.
//
// Every check that can point at a line is made here (names, parents, cycles, bind
// columns); buildSkeleton() then only builds the derived tables.
#include "core/io/skeleton_io.h"

#include <cmath>
#include <unordered_map>

#include "core/assert.h"
#include "core/internal/text_scanner.h"
#include "core/internal/validation.h"
#include "core/quaternion.h"

namespace core::io {

namespace {

using internal::NumStatus;

struct Joint {
    std::string_view name;
    std::int64_t parent = -1;
    int line = 0;
    bool hasBind = false;
    float bind[7] = {};  // px py pz qx qy qz qw, as in the file
};

class Reader {
public:
    Reader(const std::string& file, Report& report) : m_file(file), m_report(report) {}
    bool run(std::string_view text);
    std::vector<Joint> joints;
    int normalised = 0, firstNormalisedLine = 0;

private:
    bool fail(int line, const std::string& message) {
        m_report.error(m_file, line, message);
        return false;
    }
    bool readJoint(internal::TextScanner& sc, Joint& j);
    bool checkBindQuaternion(Joint& j);
    bool checkHierarchy();

    const std::string& m_file;
    Report& m_report;
};

std::string label(size_t index, std::string_view name) {
    return "joint " + std::to_string(index) + " '" + std::string(name) + "'";
}

bool Reader::readJoint(internal::TextScanner& sc, Joint& j) {
    const std::string where = label(joints.size(), j.name = sc.readToken());
    j.line = sc.line();
    // A leading U+FEFF (a second BOM, or one after blank lines) would be an invisible part
    // of the name that the writer then puts at the file's start, where it reads as the BOM:
    // the name would change on write -> read (found by fuzz/fuzz_skeleton).
    if (j.name.substr(0, 3) == "\xEF\xBB\xBF")
        return fail(j.line, where + ": the name starts with U+FEFF (a byte-order mark)");
    const auto shapeError = [&] {
        return fail(j.line, where +
                                ": expected 'name parent' or 'name parent px py pz qx qy "
                                "qz qw', got " +
                                std::to_string(sc.lineTokenCount()) + " tokens");
    };
    NumStatus s = sc.readInt(j.parent);
    if (s == NumStatus::Missing) return shapeError();
    if (s != NumStatus::Ok)
        return fail(j.line, where + ", parent: " + internal::numberMessage(s, sc.peekToken()));
    if (sc.atLineEnd()) return true;
    static const char* const kField[] = {"px", "py", "pz", "qx", "qy", "qz", "qw"};
    for (int i = 0; i < 7; ++i) {
        s = sc.readFloat(j.bind[i]);
        if (s == NumStatus::Missing) return shapeError();
        if (s != NumStatus::Ok)
            return fail(j.line, where + ", " + kField[i] + ": " +
                                    internal::numberMessage(s, sc.peekToken()));
    }
    if (!sc.atLineEnd()) return shapeError();
    j.hasBind = true;
    return checkBindQuaternion(j);
}

bool Reader::checkBindQuaternion(Joint& j) {
    float* q = j.bind + 3;
    const double len = std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] +
                                 double(q[3]) * q[3]);
    if (len == 0.0) return fail(j.line, label(joints.size(), j.name) + ": zero bind quaternion");
    if (std::fabs(len - 1.0) > kUnitTolerance) {
        for (int c = 0; c < 4; ++c) q[c] = float(q[c] / len);
        if (normalised++ == 0) firstNormalisedLine = j.line;
    }
    return true;
}

// Parent range and cycles, once every joint is known (a parent may come later).
bool Reader::checkHierarchy() {
    const auto n = static_cast<std::int64_t>(joints.size());
    std::vector<int> parents(joints.size());
    for (size_t i = 0; i < joints.size(); ++i) {
        const Joint& j = joints[i];
        if (j.parent < -1 || j.parent >= n)
            return fail(j.line, label(i, j.name) + ": parent " + std::to_string(j.parent) +
                                    " outside -1.." + std::to_string(n - 1));
        parents[i] = int(j.parent);
    }
    if (const int c = internal::findCycleJoint(parents); c >= 0) {
        std::vector<std::string> names;
        for (const Joint& j : joints) names.emplace_back(j.name);
        return fail(joints[size_t(c)].line, internal::describeCycle(parents, names, c));
    }
    return true;
}

bool Reader::run(std::string_view text) {
    if (!internal::checkEncoding(text, m_file, m_report)) return false;
    internal::TextScanner sc(text);
    std::unordered_map<std::string_view, size_t> byName;
    while (sc.nextLine()) {
        if (joints.size() == size_t(kMaxJoints))
            return fail(sc.line(), "more than " + std::to_string(kMaxJoints) + " joints");
        Joint j;
        if (!readJoint(sc, j)) return false;
        if (!joints.empty() && j.hasBind != joints.front().hasBind)
            return fail(j.line, label(joints.size(), j.name) + ": " +
                                    (j.hasBind ? "has" : "has no") +
                                    " bind transform, unlike the first joint (line " +
                                    std::to_string(joints.front().line) +
                                    "); either every line carries the 7 bind numbers or none");
        if (auto [it, fresh] = byName.emplace(j.name, joints.size()); !fresh)
            return fail(j.line, label(joints.size(), j.name) + ": duplicate name (joint " +
                                    std::to_string(it->second) + ", line " +
                                    std::to_string(joints[it->second].line) + ")");
        joints.push_back(j);
    }
    if (joints.empty())
        return fail(sc.lastSignificantLine(), "no joints (empty file or only comments)");
    return checkHierarchy();
}

}  // namespace

std::optional<SkeletonFile> readSkeleton(std::string_view text, const std::string& fileName,
                                         Report& report) {
    Reader reader(fileName, report);
    if (!reader.run(text)) return std::nullopt;
    RawSkeleton raw;
    const bool hasBind = reader.joints.front().hasBind;
    Pose bind(hasBind ? int(reader.joints.size()) : 0);
    for (size_t i = 0; i < reader.joints.size(); ++i) {
        const Joint& j = reader.joints[i];
        raw.names.emplace_back(j.name);
        raw.parents.push_back(int(j.parent));
        if (!hasBind) continue;
        bind.positions[i] = glm::vec3(j.bind[0], j.bind[1], j.bind[2]);
        bind.orientations[i] = glm::quat(j.bind[6], j.bind[3], j.bind[4], j.bind[5]);  // w x y z
    }
    if (reader.normalised > 0)
        report.warning(
            fileName, reader.firstNormalisedLine,
            std::to_string(reader.normalised) + " non-unit bind quaternions were normalised");
    std::optional<Skeleton> skeleton = buildSkeleton(raw, report, fileName);
    if (!skeleton) return std::nullopt;
    SkeletonFile out{std::move(*skeleton), std::nullopt};
    if (hasBind) out.bindPose = std::move(bind);
    return out;
}

std::optional<SkeletonFile> readSkeletonFile(const std::filesystem::path& path, Report& report) {
    std::string text;
    if (!internal::readTextFile(path, text, report)) return std::nullopt;
    return readSkeleton(text, path.filename().string(), report);
}

std::string writeSkeleton(const Skeleton& skeleton, const Pose* bindPose) {
    using internal::appendNumber;
    SKIN_ASSERT(!bindPose || bindPose->jointCount() == skeleton.jointCount(),
                "core::io::writeSkeleton(): bind pose joint count differs from the skeleton's");
    std::string out;
    for (int i = 0; i < skeleton.jointCount(); ++i) {
        out += skeleton.name(i);
        out += ' ';
        appendNumber(out, (long long)skeleton.parent(i));
        if (bindPose) {
            const glm::vec3 p = bindPose->positions[size_t(i)];
            const glm::quat q = bindPose->orientations[size_t(i)];
            for (float f : {p.x, p.y, p.z, q.x, q.y, q.z, q.w}) internal::appendField(out, f);
        }
        out += '\n';
    }
    return out;
}

bool writeSkeletonFile(const std::filesystem::path& path, const Skeleton& skeleton,
                       const Pose* bindPose, Report& report) {
    if (bindPose && bindPose->jointCount() != skeleton.jointCount()) {
        report.error(path.string(), 0,
                     "bind pose has " + std::to_string(bindPose->jointCount()) +
                         " joints, the skeleton " + std::to_string(skeleton.jointCount()));
        return false;
    }
    return internal::writeTextFile(path, writeSkeleton(skeleton, bindPose), report);
}

}  // namespace core::io
