#pragma once
// A hand-made glTF 2.0 file for tests: one skinned triangle on one bone whose clip "Grow"
// scales the bone from 1 to 2 over one second, a clip that scales a joint (the seed-formula
// backends refuse it). Written with Qt's JSON classes, buffer as a data: URI.

#include <QByteArray>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <cstring>

namespace scaled_gltf {

// The binary buffer of scaledTriangleGltf(), with the byte ranges of its views.
inline QByteArray triangleBuffer(QJsonArray& bufferViews) {
    QByteArray bin;
    auto floats = [&bin](std::initializer_list<float> values) {
        for (float v : values) {
            char bytes[4];
            std::memcpy(bytes, &v, 4);  // glTF is little endian, as is every machine we build on
            bin.append(bytes, 4);
        }
    };
    floats({1, 0, 0, 0, 1, 0, 0, 0, 1});                       // 0: positions
    bin.append(QByteArray(12, '\0'));                          // 36: joints, all 0
    floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});              // 48: weights
    bin.append(QByteArray::fromHex("0000010002000000"));       // 96: indices + pad
    floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});  // 104: inverse bind
    floats({0, 1});                                            // 168: key times
    floats({1, 1, 1, 2, 2, 2});                                // 176: scale keys
    const int views[][2] = {{0, 36}, {36, 12}, {48, 48}, {96, 6}, {104, 64}, {168, 8}, {176, 24}};
    for (const auto& v : views)
        bufferViews.append(QJsonObject{{"buffer", 0}, {"byteOffset", v[0]}, {"byteLength", v[1]}});
    return bin;
}

// One accessor per view of triangleBuffer(), in order.
inline QJsonArray triangleAccessors() {
    auto accessor = [](int view, int type, int count, const char* kind) {
        return QJsonObject{
            {"bufferView", view}, {"componentType", type}, {"count", count}, {"type", kind}};
    };
    QJsonObject position = accessor(0, 5126, 3, "VEC3");
    position["min"] = QJsonArray{0, 0, 0};
    position["max"] = QJsonArray{1, 1, 1};
    QJsonObject times = accessor(5, 5126, 2, "SCALAR");
    times["min"] = QJsonArray{0};
    times["max"] = QJsonArray{1};
    return {position,
            accessor(1, 5121, 3, "VEC4"),
            accessor(2, 5126, 3, "VEC4"),
            accessor(3, 5123, 3, "SCALAR"),
            accessor(4, 5126, 1, "MAT4"),
            times,
            accessor(6, 5126, 2, "VEC3")};
}

// A skinned glTF 2.0 triangle, vertices (1,0,0), (0,1,0), (0,0,1), all on joint "bone" at
// the origin, with one clip "Grow" whose scale channel takes the bone from 1 at 0 s to 2 at
// 1 s (linear): a clip that scales a joint.
inline QByteArray scaledTriangleGltf() {
    QJsonArray bufferViews;
    const QByteArray bin = triangleBuffer(bufferViews);
    const QJsonObject primitive{
        {"attributes", QJsonObject{{"POSITION", 0}, {"JOINTS_0", 1}, {"WEIGHTS_0", 2}}},
        {"indices", 3}};
    const QJsonObject grow{
        {"name", "Grow"},
        {"channels", QJsonArray{QJsonObject{
                         {"sampler", 0}, {"target", QJsonObject{{"node", 1}, {"path", "scale"}}}}}},
        {"samplers",
         QJsonArray{QJsonObject{{"input", 5}, {"output", 6}, {"interpolation", "LINEAR"}}}}};
    const QString uri =
        "data:application/octet-stream;base64," + QString::fromLatin1(bin.toBase64());
    const QJsonObject gltf{
        {"asset", QJsonObject{{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", QJsonArray{QJsonObject{{"nodes", QJsonArray{0, 1}}}}},
        {"nodes", QJsonArray{QJsonObject{{"name", "body"}, {"mesh", 0}, {"skin", 0}},
                             QJsonObject{{"name", "bone"}}}},
        {"skins", QJsonArray{QJsonObject{{"joints", QJsonArray{1}}, {"inverseBindMatrices", 4}}}},
        {"meshes", QJsonArray{QJsonObject{{"primitives", QJsonArray{primitive}}}}},
        {"animations", QJsonArray{grow}},
        {"accessors", triangleAccessors()},
        {"bufferViews", bufferViews},
        {"buffers", QJsonArray{QJsonObject{{"byteLength", int(bin.size())}, {"uri", uri}}}}};
    return QJsonDocument(gltf).toJson();
}

inline bool writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

}  // namespace scaled_gltf
