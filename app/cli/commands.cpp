#include "app/cli/commands.h"

namespace cli {

const std::vector<Command>& allCommands() {
    static const std::vector<Command> commands {
        {infoCommand, runInfo}, {checkCommand, runCheck}, {skinCommand, runSkin},
#if SKIN_HAVE_RENDER
            {renderCommand, runRender},
#endif
            {convertCommand, runConvert}, {compareCommand, runCompare},
            {backendsCommand, runBackends}, {benchCommand, runBench},
    };
    return commands;
}

}  // namespace cli
