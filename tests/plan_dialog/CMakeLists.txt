# "Plan to target...": the dialog plans in a worker thread and hands back a script (offscreen, as
# every unit test: tests/CMakeLists.txt).
find_package(Qt6 REQUIRED COMPONENTS Widgets Test)
evmc_add_gtest(plan_dialog_tests SOURCES plan_dialog_test.cpp LIBS evmc::gui Qt6::Test)

evmc_label_rest()
