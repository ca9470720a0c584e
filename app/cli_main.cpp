// skinspect-cli: inspect, validate, deform and convert skinned characters from a shell.

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "core/io/atomic_file.h"
#include "core/simd/kernel_target.h"

namespace {

constexpr const char* kHelp =
    "skinspect-cli: inspect skinned characters and their animations.\n"
    "\n"
    "usage: skinspect-cli COMMAND [ARGS]\n"
    "  info FILE...              counts, joint tree, frames and duration, weights, bind residual\n"
    "  info FILE... --joint NAME [--anim A] [--clip C] [--time T] [--dqs]\n"
    "                            the joint's matrix chain (local TRS, parent world, world,\n"
    "                            inverse bind, skinning, determinant; --dqs: its dual\n"
    "                            quaternion) and its twist about the bone axis at time T\n"
    "  check [--json] FILE...    validation report; exit 0 clean, 1 warnings, 2 errors\n"
    "  check FILE... --anim A [--clip C] [--backend NAME]\n"
    "                            also per clip of A: collapse findings under linear blend (or\n"
    "                            NAME) and curve warnings; notes that leave the exit code alone\n"
    "  skin --mesh M [--anim A] [--clip C] [--time T] [--backend NAME] [--once] [--nearest]\n"
    "       [--interp local|world] [--blend CLIP2 [--blend-weight W]] [--allow-partial] --out "
    "OUT.obj\n"
    "                            the mesh deformed at clip time T, as OBJ with normals\n"
    "  convert [--rate R] IN OUT rewrite a seed file normalised (.basemesh, .skeleton, "
    ".animation);\n"
    "                            an imported IN with OUT.basemesh writes its clips beside it\n"
#if SKIN_HAVE_IMPORT
    "  convert IN [ANIM...] OUT.gltf|OUT.glb\n"
    "                            a character and its clips as glTF 2.0 (IN: .basemesh or "
    "imported)\n"
#endif
    "  compare --mesh M [--anim A] [--clip C] --a BACKEND --b BACKEND [--a-space local|world]\n"
    "          [--b-space local|world] [--interp slerp|nearest] [--time T | --scan]\n"
    "          [--threshold MM] [--json]\n"
    "                            how far two backends' deformations are apart (mm): max, RMS,\n"
    "                            % of model size, worst vertex; --scan: at every key and\n"
    "                            mid-key, with each side's collapse findings\n"
    "  backends                  list the skinning backends\n"
    "  bench [--mesh M] [--anim A] [--vertices N,...] [--backends A,B,...] [--frames F]\n"
    "        [--runs R] [--threads T,...] [--positions-only] [--unit-normals] [--simd TARGET]\n"
    "        [--influences K] [--json|--csv]\n"
    "                            time the backends (ms per frame, vertices/s, x baseline,\n"
    "                            % of the memory bound); default: the shipped character;\n"
    "                            TARGET: AVX3, AVX2, SSE4, SSSE3, SCALAR (as the CPU has);\n"
    "                            K: 1..8 influences on every vertex (synthetic)\n"
#if SKIN_HAVE_RENDER
    "  render --mesh M [--anim A] [--time T] [--backend NAME] [--mode MODE] [--skeleton]\n"
    "         [--select JOINT] [--size WxH] [--texture PNG] [--frame clip|pose] [--timings]\n"
    "         [skin's pose options] --out FRAME.png\n"
    "                            offscreen OpenGL image; MODE shaded | wireframe |\n"
    "                            weights:JOINT | dominant | influences | weight-error\n"
    "                            (JOINT: name or index). Needs a display: xvfb-run -a\n"
#endif
    "\n"
    "Pose options (skin, render; info --joint takes --once, --nearest, --interp):\n"
    "  --interp local|world      between keys: each joint's local channels (default) or the\n"
    "                            keys' world poses blended (the seed lab's method)\n"
    "  --blend CLIP2             crossfade with a second clip (name, index or file) at the\n"
    "  --blend-weight W          same time in local joint space; W in [0, 1] (default 0.5)\n"
    "  --allow-partial           apply an animation file (BVH, ...) whose joint names match\n"
    "                            fewer than half of the character's animated joints\n"
    "Seed-formula backends (rigid, lbs-seed) refuse clips that scale joints.\n"
    "convert --rate R: clips written as .animation are resampled every 1/R s.\n"
    "\n"
    "FILE: .basemesh (its .skeleton beside it is read too), .skeleton, .animation.\n"
    "\n"
    "Environment: SKINSPECT_SIMD=TARGET runs the CPU kernels on that SIMD target (AVX2 on an\n"
    "AVX-512 machine, ...) for every command; a name this CPU lacks is a warning (the best\n"
    "target runs), for bench an error. bench --simd overrides it.\n";

}  // namespace

int main(int argc, char** argv) {
    core::io::ignoreFileSizeSignal();  // past `ulimit -f` a write fails with EFBIG, and is reported
    if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help") ||
        !std::strcmp(argv[1], "-h")) {
        std::fputs(kHelp, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const std::string command = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    // bench's figures depend on the target, so it refuses a bad name; elsewhere it only
    // changes speed, so the command runs on the best target.
    if (std::string error; !core::simd::applyKernelTargetFromEnvironment(&error)) {
        std::fprintf(stderr, "skinspect-cli: %s%s\n", error.c_str(),
                     command == "bench" ? "" : "; running the best target");
        if (command == "bench") return 2;
    }
    if (command == "info") return cli::runInfo(args);
    if (command == "check") return cli::runCheck(args);
    if (command == "skin") return cli::runSkin(args);
    if (command == "convert") return cli::runConvert(args);
    if (command == "backends") return cli::runBackends(args);
    if (command == "compare") return cli::runCompare(args);
    if (command == "bench") return cli::runBench(args);
#if SKIN_HAVE_RENDER
    if (command == "render") return cli::runRender(args);
#endif
    std::fprintf(stderr, "skinspect-cli: unknown command '%s'\n\n%s", command.c_str(), kHelp);
    return 2;
}
