#pragma once
// What an import found, converted, dropped and approximated: the structured form the UI
// shows after opening a file and `skinspect-cli check` prints (formatImportReport()).
// Counts refer to the merged character unless stated otherwise. Problems also go to the
// core::Report passed to importScene() as warnings; this struct holds the numbers.

#include <optional>
#include <string>
#include <vector>

namespace import {

struct WeightReport {
    int influencesPerVertex = 0;      // slots per vertex in the built mesh
    int maxInfluencesFound = 0;       // largest non-zero influence count of any vertex
    int verticesNotSummingToOne = 0;  // |sum - 1| > core::kWeightSumTolerance (renormalised)
    float minWeightSum = 0.0f;        // over weighted vertices, before normalisation
    float maxWeightSum = 0.0f;
    int unweightedVertices = 0;     // no bone weight: bound rigidly to their mesh's node
    int zeroWeightsSkipped = 0;     // weights of exactly 0 (Assimp pads glTF with them)
    int invalidWeightsSkipped = 0;  // vertex id out of range, NaN/negative weight, null array
    // The first of them: "mesh 'tri', joint 'tip', vertex 2: weight -0.25 is negative";
    // for glTF, the file's own vertex ("mesh 'tri', primitive 0, vertex 1, JOINTS_0 slot 1:
    // joint 5 is not one of the skin's 2 joints (weight 0.5)").
    std::string firstInvalidWeight;
    int invalidFacesSkipped = 0;        // faces with a vertex index out of range
    int duplicateWeightsMerged = 0;     // the same joint twice on a vertex: weights added
    int truncatedVertices = 0;          // vertices that had more than influencesPerVertex
    float largestDroppedWeight = 0.0f;  // largest weight removed by truncation (before renorm.)
    std::vector<std::string>
        jointsWithoutInfluence;  // no weight in the built mesh (after truncation)
};

struct ClipReport {
    std::string name;                    // as in the file ("" becomes "clip_N")
    double startTicks = 0.0;             // first key of any channel: clip time 0
    double endTicks = 0.0;               // last key of any channel
    double fileDurationTicks = 0.0;      // aiAnimation::mDuration (may disagree with the keys)
    double ticksPerSecond = 0.0;         // the rate used
    bool ticksPerSecondGuessed = false;  // the file said 0 (ImportOptions::defaultTicksPerSecond)
    double durationSeconds = 0.0;        // (endTicks - startTicks) / ticksPerSecond
    // The clip is not resampled: its channels keep the file's keys. keyRate is only the
    // step of the timeline and the default rate of exports that need a key grid.
    float keyRate = 0.0f;          // core::Animation::keyRate()
    bool keyRateFromKeys = false;  // every key lies on that grid
    int keyCount = 0;              // distinct key times over all channels (Animation::frameCount())
    int channels = 0;              // node channels used
    int channelsSkipped = 0;       // aimed at absent nodes, duplicated, or without keys
    int keysReordered = 0;         // channels whose key times were not increasing
    int keysDropped = 0;           // keys with a non-finite time or value (left out)
    int nonUnitRotationKeys = 0;   // rotation keys not of unit length (normalised)
    int nodes = 0;                 // hierarchy nodes of the clip (the joints' nodes and ancestors)
    // Component channels (translation, rotation or scale of one node) by interpolation;
    // the others are linear (slerp for rotations).
    int stepChannels = 0;
    int cubicSplineChannels = 0;
    // glTF: component channels read from the file itself, because Assimp 5.2.5 drops their
    // interpolation (STEP, CUBICSPLINE tangents) or misreads them (integer rotations).
    int channelsReadFromFile = 0;
    // Where the clip animates scale (flows to the palette and DQS backends; seed-formula
    // backends refuse such clips): nodes whose scale keys differ, the first of them, and
    // whether any scale (a key or a rest value) differs between axes.
    int scaledNodes = 0;
    std::string firstScaledNode = {};
    bool nonUniformScale = false;
};

struct IgnoredData {
    int morphTargets = 0;     // aiMesh::mNumAnimMeshes, summed
    int morphAnimations = 0;  // aiAnimation::mNumMorphMeshChannels + mesh channels
    int extraUvSets = 0;      // UV channels after the first, summed over meshes
    int vertexColorSets = 0;
    int cameras = 0;
    int lights = 0;
    int pointAndLineFaces = 0;   // faces with fewer than 3 vertices
    int extraMeshInstances = 0;  // further nodes showing an already imported skinned mesh
    int unattachedMeshes = 0;    // meshes no node shows (a renderer would not draw them)
};

struct ImportReport {
    std::string format;  // Assimp's SourceAsset_Format ("glTF2 Importer", ...)
    int meshes = 0;      // Assimp meshes merged into the character
    int vertices = 0;
    int faces = 0;
    int polygonsAboveTriangles = 0;  // faces with > 3 vertices (kept; fan-triangulated)
    int nonConvexPolygons = 0;       // of those, not convex (the fan is then wrong there)
    int joints = 0;
    int bones = 0;            // distinct Assimp bone names
    int nodeJoints = 0;       // joints added for meshes without bones (rigid binding)
    int rigidMeshes = 0;      // meshes without bones: bound with weight 1 to their node
    int singularOffsets = 0;  // offset matrices that were not invertible or finite
    int bonesWithoutNode = 0;
    // The first of each: "joint 'tip' of mesh 'tri' (determinant 0)", "joint 'x' of mesh 'tri'".
    std::string firstSingularOffset;
    std::string firstBoneWithoutNode;
    int renamedJoints = 0;  // names with blanks/'#', empty or duplicated, made valid
    WeightReport weights;
    float bindResidual = 0.0f;                 // core::bindResidual() of the character (file units)
    bool skinnedMeshTransformIgnored = false;  // glTF: the skinned mesh's node transform
    IgnoredData ignored;
    std::vector<ClipReport> clips;
    // Metadata as the file states it, where Assimp passes it on (FBX does): axis index
    // 0 = X, 1 = Y, 2 = Z, with a sign; the unit scale factor in centimetres per unit.
    std::optional<int> upAxis;
    std::optional<int> upAxisSign;
    std::optional<double> unitScaleFactor;
    // The texture: "" when no material names one, else what was found ("embedded '*0'
    // (png, 4096 bytes)", "'skin.png' beside the file") or why none is used (missing file).
    std::string texture;
    std::string axisNote;                     // what was done about axes and units, one sentence
    std::vector<std::string> approximations;  // what the import changed, one sentence each
    std::vector<std::string> formatNotes;     // known Assimp 5.2.5 defects for this format
};

// The report as plain text, one "key: value" line per item (for the CLI and a log pane).
std::string formatImportReport(const ImportReport& report);

}  // namespace import
