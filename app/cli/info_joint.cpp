#include "app/cli/info_joint.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>

#include "app/cli/loaded_files.h"
#include "app/cli/scene_loading.h"
#include "core/analysis/joint_chain.h"
#include "core/analysis/twist.h"
#include "core/sampling.h"

namespace cli {
namespace {

constexpr int kMaxSuggestions = 8;

int fail(std::string message) {
    while (!message.empty() && message.back() == '\n') message.pop_back();
    std::fprintf(stderr, "skinspect-cli info: %s\n", message.c_str());
    return 2;
}

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

// A joint name, or an index in range; -1 when neither.
int resolveJoint(const core::Skeleton& skeleton, const std::string& text) {
    if (const int byName = skeleton.findJoint(text); byName >= 0) return byName;
    int index = -1;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, index);
    const bool isIndex = ec == std::errc() && ptr == end;
    return isIndex && index >= 0 && index < skeleton.jointCount() ? index : -1;
}

// "no joint 'arm' in body; joints whose names contain it: upperarm_l, ...".
std::string unknownJoint(const core::Character& c, const std::string& text) {
    std::vector<std::string> close;
    const std::string needle = lower(text);
    for (const std::string& name : c.skeleton.names())
        if (lower(name).find(needle) != std::string::npos) close.push_back(name);
    std::string message = "--joint: no joint '" + text + "' in " + c.name + " (" +
                          std::to_string(c.skeleton.jointCount()) + " joints)";
    if (close.empty())
        return message + "; no joint name contains '" + text +
               "' (`skinspect-cli info MESH` lists the joint tree)";
    message += "; joints whose names contain '" + text + "':";
    for (size_t i = 0; i < close.size() && i < size_t(kMaxSuggestions); ++i)
        message += (i ? ", " : " ") + close[i];
    if (close.size() > size_t(kMaxSuggestions))
        message += ", ... (" + std::to_string(close.size() - kMaxSuggestions) + " more)";
    return message;
}

// The first character among `files` with every clip of the files that drives it.
std::optional<LoadedCharacter> takeCharacter(std::vector<LoadedFile>& files) {
    auto it = std::find_if(files.begin(), files.end(),
                           [](const LoadedFile& f) { return f.character.has_value(); });
    if (it == files.end()) return std::nullopt;
    LoadedCharacter loaded;
    loaded.character = std::move(*it->character);
    const int joints = loaded.character.skeleton.jointCount();
    for (LoadedFile& f : files) {
        if (f.animation) loaded.clips.push_back(std::move(*f.animation));  // fitted on load
        for (core::Animation& clip : f.clips)
            if (clip.jointCount() == joints) loaded.clips.push_back(std::move(clip));
    }
    return loaded;
}

// "'twist' at 2.0000 s" or "the bind pose".
std::string poseText(const core::Animation* clip, double time) {
    if (!clip) return "the bind pose";
    char buf[64];
    std::snprintf(buf, sizeof buf, " at %.4f s", time);
    return "'" + clip->name() + "'" + buf;
}

}  // namespace

int runInfoJoint(const Options& o) {
    std::vector<LoadedFile> files = loadFiles(o.positional);
    for (const LoadedFile& f : files)
        if (!f.ok()) return fail(f.report.text());
    std::optional<LoadedCharacter> loaded = takeCharacter(files);
    if (!loaded)
        return fail(
            "--joint needs a character (.basemesh or an imported model) among "
            "the files");
    std::string error;
    std::vector<core::Animation> storage;
    const core::Animation* clip = nullptr;
    core::SampleOptions options;
    const double time = o.number("time", error).value_or(0.0);
    if (!error.empty() || !readSampleOptions(o, options, error) ||
        !chooseClip(o, *loaded, storage, clip, error))
        return fail(error);
    const core::Character& c = loaded->character;
    const int joint = resolveJoint(c.skeleton, *o.value("joint"));
    if (joint < 0) return fail(unknownJoint(c, *o.value("joint")));

    const core::JointChain chain = core::jointChain(c, clip, time, options, joint);
    core::Pose pose = c.bindPose;
    if (clip) core::sample(*clip, time, options, pose);
    const double twist = core::twistDegrees(c, core::boneAxes(c), pose, joint);
    std::printf("%s, %s:\n", c.name.c_str(), poseText(clip, time).c_str());
    std::printf("%s", core::formatJointChain(c, chain, o.has("dqs")).c_str());
    std::printf("twist about the bone axis (relative to the bind pose): %.3f deg\n", twist);
    return 0;
}

}  // namespace cli
