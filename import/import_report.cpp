// formatImportReport(): the report as "key: value" lines.
#include "import/import_report.h"

#include <algorithm>
#include <sstream>

namespace import {
namespace {

// " (first: X)", or nothing without a first one.
std::string first(const std::string& what) {
    return what.empty() ? std::string() : " (first: " + what + ")";
}

void formatClip(std::ostringstream& s, const ClipReport& c) {
    s << "clip '" << c.name << "': " << c.durationSeconds << " s (ticks " << c.startTicks << ".."
      << c.endTicks << " at " << c.ticksPerSecond << "/s"
      << (c.ticksPerSecondGuessed ? ", guessed" : "") << "), " << c.keyCount << " keys, key rate "
      << c.keyRate << "/s" << (c.keyRateFromKeys ? " (the keys' grid)" : "") << ", " << c.channels
      << " channels on " << c.nodes << " nodes";
    if (c.stepChannels + c.cubicSplineChannels > 0)
        s << " (" << c.stepChannels << " step, " << c.cubicSplineChannels << " cubic spline)";
    if (c.channelsReadFromFile > 0) s << ", " << c.channelsReadFromFile << " read from the file";
    if (c.keysDropped > 0) s << ", " << c.keysDropped << " keys dropped";
    if (c.nonUnitRotationKeys > 0) s << ", " << c.nonUnitRotationKeys << " rotations normalised";
    s << ", scale ";
    if (c.scaledNodes > 0)
        s << "animated on " << c.scaledNodes << " nodes (first '" << c.firstScaledNode << "')";
    else
        s << "constant";
    s << (c.nonUniformScale ? ", non-uniform" : "") << '\n';
}

}  // namespace

std::string formatImportReport(const ImportReport& r) {
    std::ostringstream s;
    s.precision(6);
    const WeightReport& w = r.weights;
    s << "format: " << (r.format.empty() ? "unknown" : r.format) << '\n'
      << "meshes: " << r.meshes << ", vertices: " << r.vertices << ", faces: " << r.faces << " ("
      << r.polygonsAboveTriangles << " with more than 3 vertices, " << r.nonConvexPolygons
      << " not convex)\n"
      << "joints: " << r.joints << " (" << r.bones << " bones, " << r.nodeJoints << " mesh nodes)\n"
      << "influences per vertex: " << w.influencesPerVertex
      << " (most in the file: " << w.maxInfluencesFound << ")\n"
      << "truncated: " << w.truncatedVertices << " vertices, largest weight dropped "
      << w.largestDroppedWeight << '\n'
      << "weight sums: " << w.minWeightSum << ".." << w.maxWeightSum << ", "
      << w.verticesNotSummingToOne << " vertices renormalised\n"
      << "unweighted vertices: " << w.unweightedVertices << ", rigid meshes: " << r.rigidMeshes
      << '\n'
      << "skipped: " << w.zeroWeightsSkipped << " zero weights, " << w.invalidWeightsSkipped
      << " invalid weights, " << w.invalidFacesSkipped << " invalid faces, "
      << w.duplicateWeightsMerged << " repeated weights merged" << first(w.firstInvalidWeight)
      << '\n'
      << "joints without influence: " << w.jointsWithoutInfluence.size();
    for (size_t i = 0; i < w.jointsWithoutInfluence.size() && i < 10; ++i)
        s << (i ? ", " : " (") << w.jointsWithoutInfluence[i];
    if (!w.jointsWithoutInfluence.empty())
        s << (w.jointsWithoutInfluence.size() > 10 ? ", ...)" : ")");
    s << '\n'
      << "bind residual: " << r.bindResidual << '\n'
      << "singular offsets: " << r.singularOffsets << first(r.firstSingularOffset)
      << ", bones without node: " << r.bonesWithoutNode << first(r.firstBoneWithoutNode) << '\n';
    if (r.skinnedMeshTransformIgnored) s << "skinned mesh node transform: ignored (glTF)\n";
    const IgnoredData& ig = r.ignored;
    s << "ignored: " << ig.morphTargets << " morph targets, " << ig.morphAnimations
      << " morph channels, " << ig.extraUvSets << " extra UV sets, " << ig.vertexColorSets
      << " colour sets, " << ig.cameras << " cameras, " << ig.lights << " lights, "
      << ig.pointAndLineFaces << " point/line faces, " << ig.unattachedMeshes
      << " meshes in no node\n";
    s << "up axis: ";
    if (r.upAxis)
        s << "XYZ"[std::clamp(*r.upAxis, 0, 2)]
          << (r.upAxisSign.value_or(1) < 0 ? " (negative)" : "");
    else
        s << "not stated";
    s << ", unit scale factor: ";
    if (r.unitScaleFactor)
        s << *r.unitScaleFactor;
    else
        s << "not stated";
    s << " (" << r.axisNote << ")\n";
    if (!r.texture.empty()) s << "texture: " << r.texture << '\n';
    for (const ClipReport& c : r.clips) formatClip(s, c);
    for (const std::string& a : r.approximations) s << "approximated: " << a << '\n';
    for (const std::string& n : r.formatNotes) s << "note: " << n << '\n';
    return s.str();
}

}  // namespace import
