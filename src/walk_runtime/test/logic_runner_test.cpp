// LogicRunner (logic_runner.hpp): which thread runs a node's logic when an input arrives.
#include "walk_runtime/logic_runner.hpp"

#include <gtest/gtest.h>

#include <stdlib.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace walk::runtime {
namespace {

// Calls input_arrived() from a thread of its own, as a DDS listener does, and waits for it.
void arrive_from_another_thread(LogicRunner& runner) {
  std::thread listener([&] { runner.input_arrived(); });
  listener.join();
}

// True when the loop had been notified: its wait returns at once instead of after its 10 s timeout.
bool was_woken(EventLoop& loop) {
  const auto start = std::chrono::steady_clock::now();
  loop.wait(10.0);
  return std::chrono::steady_clock::now() - start < std::chrono::seconds(5);
}

TEST(LogicRunner, ByDefaultAnArrivalOnlyWakesTheLoop) {
  EventLoop loop;
  LogicRunner runner(loop, LogicThread::kLoop);
  int runs = 0;
  runner.set_logic([&] { ++runs; });
  arrive_from_another_thread(runner);
  EXPECT_EQ(runs, 0);
  EXPECT_TRUE(was_woken(loop));
  runner.run_pass([&] { ++runs; });
  EXPECT_EQ(runs, 1);
}

TEST(LogicRunner, OnArrivalTheListenerThreadRunsTheLogic) {
  EventLoop loop;
  LogicRunner runner(loop, LogicThread::kArrival);
  std::thread::id ran_on;
  runner.set_logic([&] { ran_on = std::this_thread::get_id(); });
  std::thread listener([&] { runner.input_arrived(); });
  const std::thread::id listener_id = listener.get_id();
  listener.join();
  EXPECT_EQ(ran_on, listener_id);
}

TEST(LogicRunner, BeforeSpinStartsAnArrivalWakesTheLoop) {
  EventLoop loop;
  LogicRunner runner(loop, LogicThread::kArrival);
  arrive_from_another_thread(runner);  // no logic yet: the loop runs it once spin() installs it
  EXPECT_TRUE(was_woken(loop));
  EXPECT_NO_THROW(runner.run_pass([] {}));
}

TEST(LogicRunner, AnArrivalInsideTheLogicDoesNotRunItAgain) {
  EventLoop loop;
  LogicRunner runner(loop, LogicThread::kArrival);
  int depth = 0;
  int max_depth = 0;
  int runs = 0;
  runner.set_logic([&] {
    ++runs;
    max_depth = std::max(max_depth, ++depth);
    if (runs == 1) runner.input_arrived();  // a write delivered in-process to the node's own reader
    --depth;
  });
  arrive_from_another_thread(runner);
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(max_depth, 1);
  // The loop was woken for the second input instead, and runs the logic on its next pass.
  EXPECT_TRUE(was_woken(loop));
}

TEST(LogicRunner, WhileTheLoopHoldsTheLogicAnArrivalWakesItInstead) {
  EventLoop loop;
  LogicRunner runner(loop, LogicThread::kArrival);
  int arrival_runs = 0;
  runner.set_logic([&] { ++arrival_runs; });
  runner.run_pass([&] { arrive_from_another_thread(runner); });
  EXPECT_EQ(arrival_runs, 0);
  EXPECT_TRUE(was_woken(loop));
}

TEST(LogicRunner, WhatTheLogicThrowsOnAListenerIsRethrownByTheLoop) {
  EventLoop loop;
  LogicRunner runner(loop, LogicThread::kArrival);
  runner.set_logic([] { throw std::runtime_error("bad tick"); });
  arrive_from_another_thread(runner);  // must not escape into the listener (DDS) thread
  EXPECT_THROW(runner.run_pass([] {}), std::runtime_error);
}

TEST(LogicRunner, TheEnvironmentChoosesAndABadValueIsNamed) {
  unsetenv("WALK_TICK_ON_ARRIVAL");
  EXPECT_EQ(logic_thread_from_env(), LogicThread::kLoop);
  setenv("WALK_TICK_ON_ARRIVAL", "0", 1);
  EXPECT_EQ(logic_thread_from_env(), LogicThread::kLoop);
  setenv("WALK_TICK_ON_ARRIVAL", "1", 1);
  EXPECT_EQ(logic_thread_from_env(), LogicThread::kArrival);
  setenv("WALK_TICK_ON_ARRIVAL", "yes", 1);
  try {
    logic_thread_from_env();
    ADD_FAILURE() << "accepted 'yes'";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("WALK_TICK_ON_ARRIVAL"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'yes'"), std::string::npos);
  }
  unsetenv("WALK_TICK_ON_ARRIVAL");
}

}  // namespace
}  // namespace walk::runtime
