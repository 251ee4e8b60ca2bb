#include "app/commands.hpp"
#include <stdexcept>
namespace trackdyn::app {
int cmd_design(const Args&, std::ostream&, std::ostream&) {
    throw std::runtime_error("trackdyn design: not implemented yet");
}
} // namespace trackdyn::app
