// .basemesh ("AOFF") reader and writer; the format is specified in docs/formats.md.
//
// Reading is one pass over the text with internal::TextScanner: no per-token allocation,
// std::from_chars for numbers, and every check made on the line it concerns so messages
// carry the line. The validated RawMesh then goes through buildMesh(), which finds
// nothing left to report for a file that passed here.
#include "core/io/basemesh_io.h"

#include "core/internal/text_scanner.h"
#include "core/internal/validation.h"
#include "core/skeleton.h"

namespace core::io {

namespace {

using internal::NumStatus;

struct Header {
    std::int64_t vertices = 0, faces = 0, edges = 0, influences = kSeedInfluences;
    int numbersPerVertex() const { return 3 + 5 * int(influences) + 2; }
};

// Where the first vertex of each kind of fix was, for the one warning per kind.
struct FixTally {
    int count = 0, firstVertex = -1, firstLine = 0;
    void add(bool fixed, int vertex, int line) {
        if (!fixed) return;
        if (count++ == 0) {
            firstVertex = vertex;
            firstLine = line;
        }
    }
};

class Reader {
public:
    Reader(std::string_view text, const std::string& file, int jointCount, Report& report)
        : m_text(text),
          m_sc(text),
          m_file(file),
          m_report(report),
          m_jointLimit(jointCount > 0 ? jointCount : kMaxJoints) {}
    bool run(RawMesh& raw);

private:
    bool fail(int line, const std::string& message) {
        m_report.error(m_file, line, message);
        return false;
    }
    bool readHeader();
    bool readCounts(bool onMagicLine);
    bool checkBudget();
    bool readVertex(int v, RawMesh& raw);
    bool vertexNumberError(int v, int field, NumStatus status);
    bool readFace(int f, RawMesh& raw);
    bool truncated(const char* what, std::int64_t found, std::int64_t declared);
    void warnFixes();

    std::string_view m_text;
    internal::TextScanner m_sc;
    const std::string& m_file;
    Report& m_report;
    int m_jointLimit;
    Header m_h;
    FixTally m_renormalised, m_padding;
};

bool Reader::readHeader() {
    if (!m_sc.nextLine())
        return fail(m_sc.lastSignificantLine(),
                    "expected magic 'AOFF', got no data (empty file or only comments)");
    const std::string_view magic = m_sc.readToken();
    if (magic != "AOFF")
        return fail(m_sc.line(), "expected magic 'AOFF', got " + internal::quoteToken(magic));
    if (!m_sc.atLineEnd()) return readCounts(true);
    if (!m_sc.nextLine())
        return fail(m_sc.lastSignificantLine(),
                    "expected the counts 'V F E [K]' after the magic, got the end of the file");
    return readCounts(false);
}

bool Reader::readCounts(bool onMagicLine) {
    const int line = m_sc.line();
    const int tokens = m_sc.lineTokenCount() - (onMagicLine ? 1 : 0);
    if (tokens != 3 && tokens != 4)
        return fail(line,
                    "expected the counts 'V F E [K]', got " + std::to_string(tokens) + " tokens");
    static const char* const kNames[] = {"vertex count", "face count", "edge count",
                                         "influences per vertex"};
    std::int64_t* fields[] = {&m_h.vertices, &m_h.faces, &m_h.edges, &m_h.influences};
    for (int i = 0; i < tokens; ++i) {
        const NumStatus s = m_sc.readInt(*fields[i]);
        if (s != NumStatus::Ok)
            return fail(
                line, std::string(kNames[i]) + ": " + internal::numberMessage(s, m_sc.peekToken()));
        if (*fields[i] < 0 || *fields[i] > INT32_MAX)
            return fail(line, std::string(kNames[i]) + " " + std::to_string(*fields[i]) +
                                  " outside 0.." + std::to_string(INT32_MAX));
    }
    if (m_h.influences < 1 || m_h.influences > kMaxInfluences)
        return fail(line, "influences per vertex " + std::to_string(m_h.influences) +
                              " outside 1.." + std::to_string(kMaxInfluences));
    if (m_h.vertices == 0) return fail(line, "header declares 0 vertices");
    return checkBudget();
}

// Bounds allocation by the text (bad-inputs 4): the shortest vertex line is N one-digit
// numbers with N-1 separators, the shortest face "3 0 1 2". Counts that cannot fit are
// refused before anything is reserved.
bool Reader::checkBudget() {
    const auto bytes = static_cast<std::uint64_t>(m_text.size());
    const std::uint64_t vertexBytes =
        std::uint64_t(m_h.vertices) * std::uint64_t(2 * m_h.numbersPerVertex() - 1);
    const std::uint64_t faceBytes = std::uint64_t(m_h.faces) * 7;
    if (vertexBytes > bytes)
        return fail(m_sc.line(), "header declares " + std::to_string(m_h.vertices) +
                                     " vertices but the file has only " + std::to_string(bytes) +
                                     " bytes");
    if (vertexBytes + faceBytes > bytes)
        return fail(m_sc.line(), "header declares " + std::to_string(m_h.faces) +
                                     " faces but the file has only " + std::to_string(bytes) +
                                     " bytes");
    return true;
}

std::string fieldName(int field, int k) {
    static const char* const kSlot[] = {"joint", "weight", "local x", "local y", "local z"};
    if (field < 3) return std::string(1, char('x' + field));
    if (field < 3 + 5 * k)
        return "influence " + std::to_string((field - 3) / 5) + " " + kSlot[(field - 3) % 5];
    return field == 3 + 5 * k ? "u" : "v";
}

bool Reader::vertexNumberError(int v, int field, NumStatus status) {
    const std::string where = "vertex " + std::to_string(v);
    if (status == NumStatus::Missing)
        return fail(m_sc.line(), where + ": expected " + std::to_string(m_h.numbersPerVertex()) +
                                     " numbers, got " + std::to_string(m_sc.lineTokenCount()));
    return fail(m_sc.line(), where + ", " + fieldName(field, int(m_h.influences)) + ": " +
                                 internal::numberMessage(status, m_sc.peekToken()));
}

bool Reader::readVertex(int v, RawMesh& raw) {
    if (!m_sc.nextLine()) return truncated("vertices", v, m_h.vertices);
    const int k = int(m_h.influences);
    float xyz[3], uv[2], weights[kMaxInfluences], local[kMaxInfluences][3];
    std::int64_t joints[kMaxInfluences];
    NumStatus s;
    int field = 0;
    // The hot loop: one from_chars per number, positions checked against the field list.
    for (; field < 3; ++field)
        if ((s = m_sc.readFloat(xyz[field])) != NumStatus::Ok)
            return vertexNumberError(v, field, s);
    for (int i = 0; i < k; ++i) {
        if ((s = m_sc.readInt(joints[i])) != NumStatus::Ok) return vertexNumberError(v, field, s);
        ++field;
        if ((s = m_sc.readFloat(weights[i])) != NumStatus::Ok)
            return vertexNumberError(v, field, s);
        ++field;
        for (int c = 0; c < 3; ++c, ++field)
            if ((s = m_sc.readFloat(local[i][c])) != NumStatus::Ok)
                return vertexNumberError(v, field, s);
    }
    for (int c = 0; c < 2; ++c, ++field)
        if ((s = m_sc.readFloat(uv[c])) != NumStatus::Ok) return vertexNumberError(v, field, s);
    if (!m_sc.atLineEnd())
        return fail(m_sc.line(), "vertex " + std::to_string(v) + ": expected " +
                                     std::to_string(m_h.numbersPerVertex()) + " numbers, got " +
                                     std::to_string(m_sc.lineTokenCount()));
    std::string error;
    internal::VertexFixes fixes;
    if (!internal::checkVertexSlots(v, {joints, size_t(k)}, {weights, size_t(k)}, m_jointLimit,
                                    error, fixes))
        return fail(m_sc.line(), error);
    m_renormalised.add(fixes.renormalised, v, m_sc.line());
    m_padding.add(fixes.paddingReset, v, m_sc.line());
    raw.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    raw.uvs.emplace_back(uv[0], uv[1]);
    for (int i = 0; i < k; ++i)
        raw.influences.push_back({std::uint32_t(joints[i]), weights[i],
                                  glm::vec3(local[i][0], local[i][1], local[i][2])});
    return true;
}

bool Reader::readFace(int f, RawMesh& raw) {
    if (!m_sc.nextLine()) return truncated("faces", f, m_h.faces);
    // Formatted only on the error path: this runs once per face.
    const auto where = [f] { return "face " + std::to_string(f); };
    std::int64_t n = 0;
    NumStatus s = m_sc.readInt(n);
    if (s != NumStatus::Ok)
        return fail(m_sc.line(),
                    where() + ", vertex count: " + internal::numberMessage(s, m_sc.peekToken()));
    if (n < 3)
        return fail(m_sc.line(),
                    where() + ": " + std::to_string(n) + " vertices, a face needs at least 3");
    const int tokens = m_sc.lineTokenCount();
    if (tokens != n + 1)
        return fail(m_sc.line(), where() + ": expected " + std::to_string(n + 1) +
                                     " numbers (the count " + std::to_string(n) +
                                     ", then the indices), got " + std::to_string(tokens));
    raw.faceSizes.push_back(std::uint32_t(n));
    for (std::int64_t i = 0; i < n; ++i) {
        std::int64_t index = 0;
        if ((s = m_sc.readInt(index)) != NumStatus::Ok)
            return fail(m_sc.line(), where() + ", index " + std::to_string(i) + ": " +
                                         internal::numberMessage(s, m_sc.peekToken()));
        if (index < 0 || index >= m_h.vertices)
            return fail(m_sc.line(), where() + ": vertex index " + std::to_string(index) +
                                         " outside 0.." + std::to_string(m_h.vertices - 1));
        raw.faceIndices.push_back(std::uint32_t(index));
    }
    return true;
}

bool Reader::truncated(const char* what, std::int64_t found, std::int64_t declared) {
    return fail(m_sc.lastSignificantLine(), "the file ends after " + std::to_string(found) +
                                                " of the " + std::to_string(declared) + " " + what +
                                                " the header declares");
}

void Reader::warnFixes() {
    if (m_renormalised.count > 0)
        m_report.warning(m_file, m_renormalised.firstLine,
                         "weights of " + std::to_string(m_renormalised.count) +
                             " vertices did not sum to 1 and were renormalised (first: vertex " +
                             std::to_string(m_renormalised.firstVertex) + ")");
    if (m_padding.count > 0)
        m_report.warning(m_file, m_padding.firstLine,
                         std::to_string(m_padding.count) +
                             " vertices have zero-weight "
                             "influences with a joint outside 0.." +
                             std::to_string(m_jointLimit - 1) +
                             ", reset to joint 0 (first: vertex " +
                             std::to_string(m_padding.firstVertex) + ")");
}

bool Reader::run(RawMesh& raw) {
    if (!internal::checkEncoding(m_text, m_file, m_report)) return false;
    m_sc = internal::TextScanner(m_text);
    if (!readHeader()) return false;
    raw.influencesPerVertex = int(m_h.influences);
    raw.positions.reserve(size_t(m_h.vertices));
    raw.uvs.reserve(size_t(m_h.vertices));
    raw.influences.reserve(size_t(m_h.vertices * m_h.influences));
    raw.faceSizes.reserve(size_t(m_h.faces));
    raw.faceIndices.reserve(size_t(m_h.faces) * 3);
    for (int v = 0; v < m_h.vertices; ++v)
        if (!readVertex(v, raw)) return false;
    for (int f = 0; f < m_h.faces; ++f)
        if (!readFace(f, raw)) return false;
    if (m_sc.nextLine())
        return fail(m_sc.line(), "unexpected data after the last face (header declares " +
                                     std::to_string(m_h.faces) + " faces)");
    warnFixes();
    return true;
}

}  // namespace

std::optional<SkinnedMesh> readBasemesh(std::string_view text, const std::string& fileName,
                                        int jointCount, Report& report) {
    RawMesh raw;
    Reader reader(text, fileName, jointCount, report);
    if (!reader.run(raw)) return std::nullopt;
    return buildMesh(std::move(raw), jointCount, report, fileName);
}

std::optional<SkinnedMesh> readBasemeshFile(const std::filesystem::path& path, int jointCount,
                                            Report& report) {
    std::string text;
    if (!internal::readTextFile(path, text, report)) return std::nullopt;
    return readBasemesh(text, path.filename().string(), jointCount, report);
}

std::string writeBasemesh(const SkinnedMesh& mesh) {
    using internal::appendField;
    using internal::appendNumber;
    const int k = mesh.influencesPerVertex();
    std::string out;
    out.reserve(size_t(mesh.vertexCount()) * size_t(12 * (3 + 5 * k + 2)) +
                size_t(mesh.faceIndices().size()) * 8 + 64);
    out += "AOFF\n";
    appendNumber(out, (long long)mesh.vertexCount());
    out += ' ';
    appendNumber(out, (long long)mesh.faceCount());
    out += " 0";
    if (k != kSeedInfluences) out += ' ' + std::to_string(k);
    out += '\n';
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        const glm::vec3 p = mesh.positions()[size_t(v)];
        const glm::vec2 uv = mesh.uvs()[size_t(v)];
        appendNumber(out, p.x);
        appendField(out, p.y);
        appendField(out, p.z);
        for (const Influence& in : mesh.influences(v)) {
            appendField(out, (long long)in.joint);
            appendField(out, in.weight);
            for (int c = 0; c < 3; ++c) appendField(out, in.local[c]);
        }
        appendField(out, uv.x);
        appendField(out, uv.y);
        out += '\n';
    }
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const std::uint32_t begin = mesh.faceOffsets()[size_t(f)];
        const std::uint32_t n = mesh.faceSizes()[size_t(f)];
        appendNumber(out, (long long)n);
        for (std::uint32_t i = 0; i < n; ++i)
            appendField(out, (long long)mesh.faceIndices()[begin + i]);
        out += '\n';
    }
    return out;
}

bool writeBasemeshFile(const std::filesystem::path& path, const SkinnedMesh& mesh, Report& report) {
    return internal::writeTextFile(path, writeBasemesh(mesh), report);
}

}  // namespace core::io
