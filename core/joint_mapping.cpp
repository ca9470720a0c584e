// Joint name mapping between an animation source and a character (rules in the header).
#include "core/joint_mapping.h"

#include <unordered_map>

namespace core {

namespace {

char lowerAscii(char c) {
    return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c;
}

bool isSeparator(char c) {
    return c == ' ' || c == '_' || c == '.' || c == '-';
}

// Rig prefixes exporters put before every bone name (Mixamo, 3ds Max Biped, Blender's
// default armature), lower case.
constexpr std::string_view kRigPrefixes[] = {"mixamorig", "bip001", "bip01", "armature"};

// Rule 1 for every character joint; marks the source joints it takes.
void matchExact(std::span<const std::string> sourceNames, JointMapping& m,
                std::vector<bool>& taken) {
    std::unordered_map<std::string_view, int> byName;
    for (size_t s = 0; s < sourceNames.size(); ++s)
        byName.emplace(sourceNames[s], int(s));  // first wins
    for (JointPair& p : m.pairs) {
        const auto it = byName.find(p.characterName);
        if (it == byName.end() || taken[size_t(it->second)]) continue;
        p.sourceJoint = it->second;
        p.match = JointMatch::Exact;
        taken[size_t(it->second)] = true;
    }
}

// Rule 2 for the joints rule 1 left; after it, so that a suggestion never takes a source
// joint that another character joint has by its exact name.
void matchSuggested(std::span<const std::string> sourceNames, JointMapping& m,
                    std::vector<bool>& taken) {
    std::unordered_map<std::string, std::vector<int>> byKey;  // source joints in index order
    for (size_t s = 0; s < sourceNames.size(); ++s)
        if (!taken[s]) byKey[suggestionKey(sourceNames[s])].push_back(int(s));
    for (JointPair& p : m.pairs) {
        if (p.match != JointMatch::None) continue;
        const auto it = byKey.find(suggestionKey(p.characterName));
        if (it == byKey.end()) continue;
        for (int s : it->second) {
            if (taken[size_t(s)]) continue;
            p.sourceJoint = s;
            p.match = JointMatch::Suggested;
            taken[size_t(s)] = true;
            break;
        }
    }
}

void summarise(std::span<const std::string> sourceNames, const std::vector<bool>& taken,
               JointMapping& m) {
    for (JointPair& p : m.pairs) {
        m.sourceOf.push_back(p.sourceJoint);
        if (p.sourceJoint >= 0) p.sourceName = sourceNames[size_t(p.sourceJoint)];
        m.matchedCount += p.sourceJoint >= 0;
        m.exactCount += p.match == JointMatch::Exact;
        m.animatedCount += p.animated;
        m.matchedAnimatedCount += p.animated && p.sourceJoint >= 0;
    }
    for (size_t s = 0; s < sourceNames.size(); ++s)
        if (!taken[s]) m.unmatchedSource.push_back(sourceNames[s]);
    const int total = m.animatedCount > 0 ? m.animatedCount : int(m.pairs.size());
    const int matched = m.animatedCount > 0 ? m.matchedAnimatedCount : m.matchedCount;
    m.matchedFraction = total > 0 ? double(matched) / double(total) : 0.0;
    m.needsConfirmation = total == 0 || 2 * matched < total;  // integers: exactly half is enough
}

}  // namespace

const char* toString(JointMatch match) {
    switch (match) {
        case JointMatch::Exact:
            return "exact";
        case JointMatch::Suggested:
            return "suggested";
        case JointMatch::None:
            break;
    }
    return "none";
}

std::string suggestionKey(std::string_view name) {
    if (const size_t cut = name.find_last_of(":|");
        cut != std::string_view::npos && cut + 1 < name.size())
        name = name.substr(cut + 1);
    std::string key(name);
    for (char& c : key) c = lowerAscii(c);
    for (std::string_view prefix : kRigPrefixes) {
        if (key.compare(0, prefix.size(), prefix) != 0) continue;
        size_t start = prefix.size();
        while (start < key.size() && isSeparator(key[start])) ++start;
        if (start < key.size()) key.erase(0, start);
        break;
    }
    return key;
}

const char* suggestionRuleText() {
    return "a joint without an exact name match takes the source joint whose name is equal "
           "ignoring case, "
           "namespaces (up to the last ':' or '|') and rig prefixes (mixamorig, Bip01, Bip001, "
           "Armature), "
           "e.g. mixamorig:Hips -> Hips";
}

std::string describeMapping(const JointMapping& m, int maxNames) {
    auto list = [maxNames](const std::vector<std::string>& names) {
        std::string s;
        for (size_t i = 0; i < names.size() && int(i) < maxNames; ++i)
            s += (i ? ", " : "") + names[i];
        return int(names.size()) > maxNames ? s + ", ..." : s;
    };
    std::vector<std::string> unmatched;
    for (const JointPair& p : m.pairs)
        if (p.sourceJoint < 0) unmatched.push_back(p.characterName);
    const bool animated = m.animatedCount > 0;
    std::string s = std::to_string(animated ? m.matchedAnimatedCount : m.matchedCount) + " of " +
                    std::to_string(animated ? m.animatedCount : int(m.pairs.size())) +
                    (animated ? " animated" : "") + " joints matched (" +
                    std::to_string(int(m.matchedFraction * 100.0 + 0.5)) + "%); of all " +
                    std::to_string(m.pairs.size()) + " joints " + std::to_string(m.matchedCount) +
                    " matched (" + std::to_string(m.exactCount) + " exact, " +
                    std::to_string(m.matchedCount - m.exactCount) + " suggested)";
    if (!unmatched.empty())
        s += "; character joints without a match (" + std::to_string(unmatched.size()) +
             "): " + list(unmatched);
    if (!m.unmatchedSource.empty())
        s += "; source joints unused (" + std::to_string(m.unmatchedSource.size()) +
             "): " + list(m.unmatchedSource);
    return s;
}

std::vector<bool> animatedJoints(const Character& character) {
    std::vector<bool> animated(size_t(character.skeleton.jointCount()), false);
    for (const Influence& i : character.mesh.influences())
        if (i.weight > 0.0f && i.joint < animated.size()) animated[i.joint] = true;
    return animated;
}

JointMapping mapJoints(std::span<const std::string> characterNames,
                       const std::vector<bool>& animated,
                       std::span<const std::string> sourceNames) {
    JointMapping m;
    m.pairs.resize(characterNames.size());
    for (size_t j = 0; j < characterNames.size(); ++j) {
        m.pairs[j].characterJoint = int(j);
        m.pairs[j].characterName = characterNames[j];
        m.pairs[j].animated = j < animated.size() && animated[j];
    }
    std::vector<bool> taken(sourceNames.size(), false);
    matchExact(sourceNames, m, taken);
    matchSuggested(sourceNames, m, taken);
    summarise(sourceNames, taken, m);
    return m;
}

JointMapping mapJoints(const Character& character, const Skeleton& source) {
    return mapJoints(character.skeleton.names(), animatedJoints(character), source.names());
}

}  // namespace core
