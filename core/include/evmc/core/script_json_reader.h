// Reads one evmc-script or evmc-shape object whose "cubes" and "maneuvers" arrays a streaming
// json::parse hands over element by element (json.h). parseScriptJson (script.h) reads a file that is
// one such object; a project file holds two and reads both in a single pass over its own text, so
// neither is copied, and the errors name their place in that text.
#pragma once

#include "evmc/core/json.h"
#include "evmc/core/script.h"

#include <memory>
#include <string>
#include <string_view>

namespace evmc::core {

class ScriptJsonReader {
public:
    // `file` goes into the messages.
    explicit ScriptJsonReader(const std::string& file);
    ~ScriptJsonReader();
    ScriptJsonReader(const ScriptJsonReader&) = delete;
    ScriptJsonReader& operator=(const ScriptJsonReader&) = delete;

    // An element of the object's "cubes" or "maneuvers" array (`array` says which), in file order.
    void element(std::string_view array, std::size_t index, const json::Value& element);
    // Once the text has proved to be JSON: the object itself (its streamed arrays left empty). Field
    // names in the errors are relative to the object ("cubes[2].id").
    LoadResult finish(const json::Value& object);

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace evmc::core
