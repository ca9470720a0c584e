#pragma once
// A small BVH motion file written by the tests: five joints, names[0] the root with the
// chains names[1] -> names[2] and names[3] -> names[4] (an End Site closing each), 4 frames
// at 10 frames per second, every joint turning by its own amount. The joint names are the
// test's: the same figure under other names (prefixed, renamed, upper-case) exercises the
// joint mapping (core/joint_mapping.h).

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QStringList>

namespace bvh_figure {

inline const QStringList kNames{"Hips", "Spine", "Head", "LeftLeg", "LeftFoot"};

inline QByteArray text(const QStringList& names) {
    auto joint = [&](int i, const char* offset, const QByteArray& inner) {
        return "JOINT " + names[i].toUtf8() + "\n{\nOFFSET " + offset +
               "\nCHANNELS 3 Zrotation Xrotation Yrotation\n" + inner + "}\n";
    };
    const QByteArray end = "End Site\n{\nOFFSET 0 2 0\n}\n";
    QByteArray out = "HIERARCHY\nROOT " + names[0].toUtf8() +
                     "\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation "
                     "Xrotation Yrotation\n" +
                     joint(1, "0 3 0", joint(2, "0 3 0", end)) +
                     joint(3, "2 -1 0", joint(4, "0 -3 0", end)) +
                     "}\nMOTION\nFrames: 4\nFrame Time: 0.1\n";
    for (int f = 0; f < 4; ++f) {
        out += QByteArray::number(0.5 * f) + " 0 0";
        for (int j = 0; j < 5; ++j)
            out += " " + QByteArray::number(7.0 * f * (j + 1)) + " " + QByteArray::number(3.0 * f) +
                   " " + QByteArray::number(-5.0 * f * j);
        out += '\n';
    }
    return out;
}

// Writes text(names) to `path`; false when it cannot.
inline bool write(const QString& path, const QStringList& names) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(text(names)) > 0;
}

// kNames with `prefix` before each ("mixamorig:" -> "mixamorig:Hips", ...).
inline QStringList prefixed(const QString& prefix) {
    QStringList out;
    for (const QString& n : kNames) out << prefix + n;
    return out;
}

}  // namespace bvh_figure
