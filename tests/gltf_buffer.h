#pragma once
// Hand-made glTF 2.0 buffer data for the import tests: each accessor on its own 4-byte
// aligned buffer view of buffer 0. `views()` and `accessors()` are the JSON array bodies,
// `bin` the buffer's bytes (for a data: URI or a .bin beside the file).

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <vector>

namespace gltf_test {

class Buffer {
public:
    // Each returns the new accessor's index.
    int floats(const std::vector<float>& values, const char* type, int count) {
        QByteArray bytes;
        for (float f : values) bytes.append(reinterpret_cast<const char*>(&f), 4);
        return add(bytes, type, 5126, count, false);
    }
    // Normalised signed shorts (glTF's integer rotations).
    int shorts(const std::vector<qint16>& values, const char* type, int count) {
        QByteArray bytes;
        for (qint16 v : values) bytes.append(reinterpret_cast<const char*>(&v), 2);
        return add(bytes, type, 5122, count, true);
    }
    int bytes(const std::vector<quint8>& values, const char* type, int count) {
        QByteArray b;
        for (quint8 v : values) b.append(char(v));
        return add(b, type, 5121, count, false);
    }
    QString views() const { return m_views.join(", "); }
    QString accessors() const { return m_accessors.join(", "); }
    QByteArray bin;

private:
    int add(const QByteArray& data, const char* type, int componentType, int count,
            bool normalized) {
        m_views << QString(R"({"buffer": 0, "byteOffset": %1, "byteLength": %2})")
                       .arg(bin.size())
                       .arg(data.size());
        m_accessors
            << QString(R"({"bufferView": %1, "componentType": %2, "count": %3, "type": "%4"%5})")
                   .arg(m_views.size() - 1)
                   .arg(componentType)
                   .arg(count)
                   .arg(type)
                   .arg(normalized ? R"(, "normalized": true)" : "");
        bin.append(data);
        while (bin.size() % 4) bin.append('\0');
        return int(m_accessors.size()) - 1;
    }
    QStringList m_views, m_accessors;
};

}  // namespace gltf_test
