// .animation reader and writer; the format is specified in docs/formats.md.
//
// Key lines are parsed into flat arrays first, because without a joint count in the
// header the split into frames is only known once every line has been counted.
#include "core/io/animation_io.h"

#include <algorithm>
#include <cmath>

#include "core/internal/text_scanner.h"
#include "core/quaternion.h"
#include "core/skeleton.h"

namespace core::io {

namespace {

using internal::NumStatus;

class Reader {
public:
    Reader(const std::string& file, int callerJoints, Report& report)
        : m_file(file), m_callerJoints(std::max(callerJoints, 0)), m_report(report) {}
    bool run(std::string_view text, RawAnimation& out);

private:
    bool fail(int line, const std::string& message) {
        m_report.error(m_file, line, message);
        return false;
    }
    bool readHeader(internal::TextScanner& sc, size_t bytes);
    bool readKey(internal::TextScanner& sc);
    std::string keyLabel(std::int64_t index) const;
    std::string expectedText() const;
    bool splitIntoFrames(int lastLine, RawAnimation& out);

    const std::string& m_file;
    int m_callerJoints;
    Report& m_report;
    std::int64_t m_frames = 0, m_joints = 0;  // m_joints 0 until known
    float m_keyRate = kDefaultKeyRate;
    std::vector<glm::vec3> m_positions;
    std::vector<glm::quat> m_orientations;
    int m_normalised = 0, m_firstNormalisedLine = 0;
};

bool Reader::readHeader(internal::TextScanner& sc, size_t bytes) {
    if (!sc.nextLine())
        return fail(sc.lastSignificantLine(),
                    "expected the header 'frames [joints [keyRate]]', got no data (empty file "
                    "or only comments)");
    const int line = sc.line();
    const int tokens = sc.lineTokenCount();
    if (tokens > 3)
        return fail(line, "expected the header 'frames [joints [keyRate]]', got " +
                              std::to_string(tokens) + " tokens");
    NumStatus s = sc.readInt(m_frames);
    if (s != NumStatus::Ok)
        return fail(line, "frame count: " + internal::numberMessage(s, sc.peekToken()));
    if (m_frames < 1 || m_frames > INT32_MAX)
        return fail(line,
                    "animation has " + std::to_string(m_frames) + " frames; it needs at least 1");
    if (tokens >= 2) {
        if ((s = sc.readInt(m_joints)) != NumStatus::Ok)
            return fail(line, "joint count: " + internal::numberMessage(s, sc.peekToken()));
        if (m_joints < 1 || m_joints > kMaxJoints)
            return fail(line, "joint count " + std::to_string(m_joints) + " outside 1.." +
                                  std::to_string(kMaxJoints));
        if (m_callerJoints > 0 && m_joints != m_callerJoints)
            return fail(line, "animation has " + std::to_string(m_joints) +
                                  " joints per frame, the character has " +
                                  std::to_string(m_callerJoints));
    }
    if (tokens == 3) {
        if ((s = sc.readFloat(m_keyRate)) != NumStatus::Ok)
            return fail(line, "key rate: " + internal::numberMessage(s, sc.peekToken()));
        if (m_keyRate <= 0.0f) {
            std::string rate;
            internal::appendNumber(rate, m_keyRate);
            return fail(line, "key rate " + rate + " must be > 0");
        }
    }
    if (m_joints == 0) m_joints = m_callerJoints;
    // Reserve only what the text can hold (a key line is at least 7 one-digit numbers and
    // 6 blanks), so absurd counts cost no memory (bad-inputs 4); the count mismatch itself
    // is reported once the lines have been counted.
    const std::uint64_t fits = bytes / 13;
    const auto expected = std::uint64_t(m_frames) * std::uint64_t(m_joints);
    m_positions.reserve(size_t(std::min(expected, fits)));
    m_orientations.reserve(size_t(std::min(expected, fits)));
    return true;
}

std::string Reader::keyLabel(std::int64_t index) const {
    if (m_joints == 0) return "key line " + std::to_string(index);
    return "frame " + std::to_string(index / m_joints) + ", joint " +
           std::to_string(index % m_joints);
}

std::string Reader::expectedText() const {
    return std::to_string(m_frames * m_joints) + " key lines (" + std::to_string(m_frames) +
           " frames x " + std::to_string(m_joints) + " joints)";
}

bool Reader::readKey(internal::TextScanner& sc) {
    static constexpr std::string_view kField[] = {"px", "py", "pz", "qx", "qy", "qz", "qw"};
    const auto index = static_cast<std::int64_t>(m_positions.size());
    float v[7];
    int read = 0;
    for (; read < 7; ++read) {
        const NumStatus s = sc.readFloat(v[read]);
        if (s == NumStatus::Missing) break;
        if (s != NumStatus::Ok)
            return fail(sc.line(), keyLabel(index) + ", " + std::string(kField[read]) + ": " +
                                       internal::numberMessage(s, sc.peekToken()));
    }
    if (read != 7 || !sc.atLineEnd())
        return fail(sc.line(), keyLabel(index) +
                                   ": expected 7 numbers (px py pz qx qy qz qw), got " +
                                   std::to_string(sc.lineTokenCount()));
    // The file's order is x y z w; glm::quat's constructor takes (w, x, y, z).
    glm::quat q(v[6], v[3], v[4], v[5]);
    const double len =
        std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z + double(q.w) * q.w);
    if (len == 0.0) return fail(sc.line(), keyLabel(index) + ": zero quaternion");
    if (std::fabs(len - 1.0) > kUnitTolerance) {
        q = glm::quat(float(q.w / len), float(q.x / len), float(q.y / len), float(q.z / len));
        if (m_normalised++ == 0) m_firstNormalisedLine = sc.line();
    }
    m_positions.emplace_back(v[0], v[1], v[2]);
    m_orientations.push_back(q);
    return true;
}

bool Reader::splitIntoFrames(int lastLine, RawAnimation& out) {
    const auto found = static_cast<std::int64_t>(m_positions.size());
    if (m_joints == 0) {  // no joint count anywhere: lines / frames must divide exactly
        if (found == 0 || found % m_frames != 0)
            return fail(lastLine, std::to_string(found) + " key lines do not divide into " +
                                      std::to_string(m_frames) + " frames");
        m_joints = found / m_frames;
        if (m_joints > kMaxJoints)
            return fail(lastLine, std::to_string(m_joints) + " joints per frame, more than " +
                                      std::to_string(kMaxJoints));
    } else if (found != m_frames * m_joints) {
        return fail(lastLine, "expected " + expectedText() + ", found " + std::to_string(found) +
                                  " before the end of the file");
    }
    out.keyRate = m_keyRate;
    out.keys.resize(size_t(m_frames));
    for (std::int64_t f = 0; f < m_frames; ++f) {
        Pose& key = out.keys[size_t(f)];
        const auto begin = f * m_joints, end = begin + m_joints;
        key.positions.assign(m_positions.begin() + begin, m_positions.begin() + end);
        key.orientations.assign(m_orientations.begin() + begin, m_orientations.begin() + end);
    }
    return true;
}

bool Reader::run(std::string_view text, RawAnimation& out) {
    if (!internal::checkEncoding(text, m_file, m_report)) return false;
    internal::TextScanner sc(text);
    if (!readHeader(sc, text.size())) return false;
    const std::int64_t expected = m_frames * m_joints;  // 0 when the joint count is unknown
    while (sc.nextLine()) {
        if (expected > 0 && std::int64_t(m_positions.size()) == expected) {
            const int extraLine = sc.line();
            std::int64_t found = expected + 1;
            while (sc.nextLine()) ++found;
            return fail(extraLine, "expected " + expectedText() + ", found " +
                                       std::to_string(found) + "; this is the first extra line");
        }
        if (!readKey(sc)) return false;
    }
    if (!splitIntoFrames(sc.lastSignificantLine(), out)) return false;
    if (m_normalised > 0)
        m_report.warning(m_file, m_firstNormalisedLine,
                         std::to_string(m_normalised) + " non-unit quaternions were normalised");
    return true;
}

}  // namespace

std::optional<Animation> readAnimation(std::string_view text, const std::string& fileName,
                                       const std::string& name, int jointCount, Report& report,
                                       std::span<const int> parents) {
    RawAnimation raw;
    raw.name = name;
    Reader reader(fileName, jointCount, report);
    if (!reader.run(text, raw)) return std::nullopt;
    // The hierarchy applies only to a clip of its joint count (else checkAnimationFits()
    // refuses the clip and the parents do not matter).
    const bool fits = !raw.keys.empty() && parents.size() == raw.keys.front().positions.size();
    return buildAnimation(std::move(raw), fits ? parents : std::span<const int>{}, report,
                          fileName);
}

std::optional<Animation> readAnimationFile(const std::filesystem::path& path, int jointCount,
                                           Report& report, std::span<const int> parents) {
    std::string text;
    if (!internal::readTextFile(path, text, report)) return std::nullopt;
    return readAnimation(text, path.filename().string(), path.stem().string(), jointCount, report,
                         parents);
}

std::string writeAnimation(const Animation& animation) {
    using internal::appendNumber;
    std::string out;
    out.reserve(size_t(animation.frameCount()) * size_t(animation.jointCount()) * 80 + 32);
    appendNumber(out, (long long)animation.frameCount());
    out += ' ';
    appendNumber(out, (long long)animation.jointCount());
    if (animation.keyRate() != kDefaultKeyRate) internal::appendField(out, animation.keyRate());
    out += '\n';
    for (int f = 0; f < animation.frameCount(); ++f) {
        const Pose& key = animation.key(f);
        for (int j = 0; j < key.jointCount(); ++j) {
            const glm::vec3 p = key.positions[size_t(j)];
            const glm::quat q = key.orientations[size_t(j)];
            appendNumber(out, p.x);
            for (float v : {p.y, p.z, q.x, q.y, q.z, q.w}) internal::appendField(out, v);
            out += '\n';
        }
    }
    return out;
}

bool writeAnimationFile(const std::filesystem::path& path, const Animation& animation,
                        Report& report) {
    return internal::writeTextFile(path, writeAnimation(animation), report);
}

}  // namespace core::io
