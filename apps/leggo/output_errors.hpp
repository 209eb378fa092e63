#pragma once
// The one place an error becomes an exit status and a message, for every
// subcommand: bad input — a file, line and key (config::ConfigError), or a
// path leggo may not replace (io::OutputRefused) — is 2; no peer on a
// shared-memory link (hardware::LinkError) is 4; anything else, a write the
// system refused included, is 1. main() catches what a command lets through;
// a command catches only where it must tidy up first.

#include <exception>
#include <string_view>

namespace leggo::app {

/// Prints "leggo COMMAND: what" on stderr and returns the exit status for `e`.
int exitFor(std::string_view command, const std::exception& e);

/// After a command: what it printed must have reached standard output
/// (`leggo model > /dev/full` exited 0 with nothing written). A failed write
/// or flush is exit 1 with the reason, unless the command already failed.
int checkStandardOutput(std::string_view command, int rc);

}  // namespace leggo::app
