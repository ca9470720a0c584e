#include "import/internal/worker_protocol.h"

#include <charconv>
#include <cstdio>

namespace import::internal {
namespace {

std::string number(double v) {
    char buffer[64];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, r.ptr);
}

template <class T>
bool parse(const std::string& text, T& value) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end;
}

}  // namespace

std::vector<std::string> workerArguments(const WorkerRequest& r) {
    std::vector<std::string> args = {
        "--memory-limit",     std::to_string(r.memoryLimit),
        "--cpu-limit",        number(r.cpuLimit),
        "--max-influences",   std::to_string(r.options.maxInfluences),
        "--key-rate",         number(r.options.keyRate),
        "--ticks-per-second", number(r.options.defaultTicksPerSecond),
        "--max-clip-samples", std::to_string(r.options.maxClipSamples)};
    if (r.options.triangulate) args.push_back("--triangulate");
    if (r.options.convertToYUp) args.push_back("--y-up");
    args.push_back(r.input);
    args.push_back(r.output);
    return args;
}

bool parseWorkerArguments(const std::vector<std::string>& args, WorkerRequest& r,
                          std::string& error) {
    std::vector<std::string> files;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--triangulate") {
            r.options.triangulate = true;
            continue;
        }
        if (a == "--y-up") {
            r.options.convertToYUp = true;
            continue;
        }
        if (a.rfind("--", 0) != 0) {
            files.push_back(a);
            continue;
        }
        if (i + 1 >= args.size()) {
            error = a + ": a value is missing";
            return false;
        }
        const std::string& v = args[++i];
        bool ok = false;
        if (a == "--memory-limit")
            ok = parse(v, r.memoryLimit);
        else if (a == "--cpu-limit")
            ok = parse(v, r.cpuLimit);
        else if (a == "--max-influences")
            ok = parse(v, r.options.maxInfluences);
        else if (a == "--key-rate")
            ok = parse(v, r.options.keyRate);
        else if (a == "--ticks-per-second")
            ok = parse(v, r.options.defaultTicksPerSecond);
        else if (a == "--max-clip-samples")
            ok = parse(v, r.options.maxClipSamples);
        else {
            error = a + ": unknown option";
            return false;
        }
        if (!ok) {
            error = a + ": not a number: " + v;
            return false;
        }
    }
    if (files.size() != 2) {
        error = "expected IN and OUT, got " + std::to_string(files.size()) + " file names";
        return false;
    }
    r.input = files[0];
    r.output = files[1];
    return true;
}

}  // namespace import::internal
