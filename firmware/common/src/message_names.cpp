#include "evmc/protocol/message_names.h"

#include "evmc/protocol/messages.h"

namespace evmc {
namespace protocol {

const char* messageTypeName(uint8_t type)
{
    switch (type) {
    case kMsgPing: return "PING";
    case kMsgStatus: return "STATUS";
    case kMsgSchedule: return "SCHEDULE";
    case kMsgCommands: return "COMMANDS";
    case kMsgArm: return "ARM";
    case kMsgTrigger: return "TRIGGER";
    case kMsgAbort: return "ABORT";
    case kMsgAllOff: return "ALL_OFF";
    case kMsgClear: return "CLEAR";
    case kMsgAck: return "ACK";
    case kMsgNak: return "NAK";
    case kMsgStatusReport: return "STATUS_REPORT";
    default: return "?";
    }
}

const char* stateName(uint8_t state)
{
    switch (state) {
    case kStateIdle: return "idle";
    case kStateArmed: return "armed";
    case kStateRunning: return "running";
    default: return "?";
    }
}

} // namespace protocol
} // namespace evmc
