// Translation context of the link's user-visible texts.
#pragma once

#include <QCoreApplication>

namespace evmc::app::link {

class Text {
    Q_DECLARE_TR_FUNCTIONS(evmc::app::link::Text)
};

} // namespace evmc::app::link
