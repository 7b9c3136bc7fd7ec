#include "evmc/preview/sim_config.h"

#include "evmc/core/message.h"

namespace evmc::preview {

// Marked for translation: the command line shows them; as --env values they stay English.
const char* environmentName(Environment e)
{
    switch (e) {
    case Environment::Microgravity: return EVMC_MSG("microgravity");
    case Environment::AirTable: return EVMC_MSG("airtable");
    case Environment::Gravity: return EVMC_MSG("gravity");
    }
    return "";
}

std::optional<Environment> environmentFromName(std::string_view s)
{
    if (s == "microgravity") return Environment::Microgravity;
    if (s == "airtable" || s == "air-table") return Environment::AirTable;
    if (s == "gravity") return Environment::Gravity;
    return std::nullopt;
}

const char* supportName(Support s)
{
    switch (s) {
    case Support::Auto: return "auto";
    case Support::Free: return "free";
    case Support::Anchored: return "anchored";
    }
    return "";
}

std::optional<Support> supportFromName(std::string_view s)
{
    if (s == "auto") return Support::Auto;
    if (s == "free") return Support::Free;
    if (s == "anchored") return Support::Anchored;
    return std::nullopt;
}

} // namespace evmc::preview
