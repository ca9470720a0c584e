#pragma once
// `skinspect-cli info FILE... --joint NAME [--anim A] [--clip C] [--time T] [--dqs]
// [--once] [--nearest] [--interp local|world] [--allow-partial]`: one joint's matrix chain
// at one time (core::jointChain, core::formatJointChain) and its twist about the bone axis
// (core::twistDegrees), instead of the files' summaries.

#include "app/cli/options.h"

namespace cli {

// The character is the first one among `o.positional`; the clip is --anim's (read like
// `skin --anim`), else one of the clips of the files (--clip picks, default the first;
// clips of another skeleton are left out), else the bind pose. Exit code: 0; 2 for files
// that do not load, a missing character, an unknown clip or joint (the message names
// joints whose names contain the text given).
int runInfoJoint(const Options& o);

}  // namespace cli
