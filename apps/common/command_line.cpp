#include "command_line.h"

#include <algorithm>
#include <new>
#include <sstream>

#include <boost/program_options/errors.hpp>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d::apps {

namespace {

std::string usage(const std::string& program, const std::string& description,
                  const std::vector<Command>& commands) {
  std::size_t width = 0;
  for (const Command& command : commands) width = std::max(width, command.name.size());
  std::ostringstream text;
  text << "usage: " << program << " COMMAND [OPTIONS]\n\n" << description << "\n\ncommands:\n";
  for (const Command& command : commands)
    text << "  " << command.name << std::string(width + 3 - command.name.size(), ' ')
         << command.summary << "\n";
  text << "\nRun '" << program << " COMMAND --help' for the options of a command.\n";
  return text.str();
}

}  // namespace

int runCommands(const std::string& program, const std::string& description,
                const std::vector<Command>& commands, int argc, char** argv) {
  if (argc < 2) {
    std::cerr << usage(program, description, commands);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    std::cout << usage(program, description, commands);
    return 0;
  }
  const auto command = std::find_if(commands.begin(), commands.end(),
                                    [&](const Command& c) { return c.name == name; });
  if (command == commands.end()) {
    std::cerr << program << ": unknown command '" << name << "'\n\n"
              << usage(program, description, commands);
    return 2;
  }
  const std::string context = program + " " + name + ": ";
  try {
    return command->run(std::vector<std::string>(argv + 2, argv + argc));
  } catch (const Error& error) {
    std::cerr << context << error.what() << "\n";
    return 2;
  } catch (const boost::program_options::error& error) {
    std::cerr << context << error.what() << " (see --help)\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << context << "out of memory\n";
    return 3;
  } catch (const std::exception& error) {
    std::cerr << context << error.what() << "\n";
    return 2;
  }
}

}  // namespace grabcut3d::apps
