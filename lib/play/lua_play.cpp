#include "ssltool/play/lua_play.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <lua.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/core/text_file.hpp"
#include "ssltool/strategy/game_state.hpp"
#include "ssltool/strategy/motion.hpp"
#include "ssltool/strategy/skills.hpp"
#include "ssltool/strategy/ssltool_ai.hpp"

// Lua's errors are longjmps (liblua5.4 is C): every Lua API call that may raise runs inside a
// lua_pcall of one of the C functions below, and none of them holds a C++ object with a destructor
// across such a call; C++ exceptions are caught in the C function that called the C++ code and become
// Lua errors once that object is gone (skillResult).

namespace ssl {
namespace {

/// The count hook runs once this many VM instructions.
constexpr int kHookPeriod = 1000;
/// The longest message a skill's C++ error gives its Lua error [chars].
constexpr std::size_t kMessageChars = 200;

/// What a play may still spend: the allocator's and the count hook's state (their userdata).
struct Budget {
  std::size_t memory_used = 0, memory_limit = 0;  ///< [bytes]
  std::uint64_t instructions = 0, instruction_limit = 0;
  bool instructions_spent = false;
  char where[LUA_IDSIZE + 24] = "";  ///< "chunk:line" where the instructions ran out
};

/// The state's allocator: the C library's, refusing what would take the state past its limit.
void* allocate(void* ud, void* block, std::size_t old_size, std::size_t new_size) {
  Budget& budget = *static_cast<Budget*>(ud);
  const std::size_t old_bytes = block != nullptr ? old_size : 0;  // a new block's old_size is its type
  if (new_size == 0) {
    std::free(block);
    budget.memory_used -= old_bytes;
    return nullptr;
  }
  if (new_size > old_bytes && new_size - old_bytes > budget.memory_limit - budget.memory_used) return nullptr;
  void* grown = std::realloc(block, new_size);
  if (grown == nullptr) return nullptr;
  budget.memory_used = budget.memory_used - old_bytes + new_size;
  return grown;
}

/// Every kHookPeriod instructions: an error once the call has run its limit, and from then on at every
/// instruction, so that a pcall of the play's cannot go on looping (the error it caught is raised
/// again at its next instruction, pcall by pcall up to the play's call).
void countHook(lua_State* L, lua_Debug* ar) {
  void* ud = nullptr;
  lua_getallocf(L, &ud);
  Budget& budget = *static_cast<Budget*>(ud);
  if (!budget.instructions_spent) {
    budget.instructions += kHookPeriod;
    if (budget.instructions <= budget.instruction_limit) return;
    budget.instructions_spent = true;
    if (lua_getinfo(L, "Sl", ar) != 0) {
      std::snprintf(budget.where, sizeof budget.where, "%s:%d", ar->short_src, ar->currentline);
    }
    lua_sethook(L, &countHook, LUA_MASKCOUNT, 1);
  }
  lua_pushliteral(L, "the play's instructions are spent");
  lua_error(L);
}

/// Closes a state with its instructions spent, so that a finalizer of the play's stops at once.
struct StateCloser {
  void operator()(lua_State* L) const {
    void* ud = nullptr;
    lua_getallocf(L, &ud);
    static_cast<Budget*>(ud)->instructions_spent = true;
    lua_sethook(L, &countHook, LUA_MASKCOUNT, 1);
    lua_close(L);
  }
};

/// The base library's load(chunk [, chunkname [, mode [, env]]]) for text chunks only.
int loadText(lua_State* L) {
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_pushvalue(L, 1);
  if (n >= 2) lua_pushvalue(L, 2); else lua_pushnil(L);
  lua_pushliteral(L, "t");
  if (n >= 4) lua_pushvalue(L, 4);
  lua_call(L, n >= 4 ? 4 : 3, LUA_MULTRET);
  return lua_gettop(L) - n;
}

/// print(...) as Lua's, on stderr (stdout may carry a report).
int printToStderr(lua_State* L) {
  const int n = lua_gettop(L);
  for (int i = 1; i <= n; ++i) {
    std::size_t length = 0;
    const char* text = luaL_tolstring(L, i, &length);
    if (i > 1) std::fputc('\t', stderr);
    std::fwrite(text, 1, length, stderr);
    lua_pop(L, 1);
  }
  std::fputc('\n', stderr);
  return 0;
}

double headingOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }

int checkId(lua_State* L, int arg) {
  const lua_Integer id = luaL_checkinteger(L, arg);
  if (id < 0 || id > kMaxRobotId) return luaL_argerror(L, arg, "a robot id in 0..15 expected");
  return static_cast<int>(id);
}

double checkFinite(lua_State* L, int arg) {
  const double value = luaL_checknumber(L, arg);
  if (!std::isfinite(value)) luaL_argerror(L, arg, "a finite number expected");
  return value;
}

void setNumber(lua_State* L, const char* key, double value) {
  lua_pushnumber(L, value);
  lua_setfield(L, -2, key);
}

void pushPoint(lua_State* L, const Vec2& p) {
  lua_createtable(L, 0, 2);
  setNumber(L, "x", p.x());
  setNumber(L, "y", p.y());
}

/// The goalkeeper of `team`: the referee's, else the robot the state marks, else −1.
int keeperOf(const WorldState& state, TeamColor team) {
  if (state.referee) {
    const int id = team == TeamColor::kBlue ? state.referee->blue_goalkeeper : state.referee->yellow_goalkeeper;
    if (id >= 0) return id;
  }
  for (const RobotState& r : state.robots)
    if (r.team == team && r.goalie) return r.id;
  return -1;
}

/// A failed lua_pcall: its status and the error's text.
struct Failure {
  int status = LUA_OK;
  std::string message;
};

class LuaPlayAi final : public TeamAi {
 public:
  LuaPlayAi(const std::string& path, const TeamSide& side, const FieldGeometry& field, const RobotParams& robot,
            const StrategyParams& params, const PassParams& pass, const LuaPlayLimits& limits)
      : path_(path), name_(std::filesystem::path(path).stem().string()),
        chunk_name_(std::filesystem::path(path).filename().string()), context_{field, side, robot, params, pass},
        limits_(limits), phases_(side.us) {
    SSL_DEMAND(limits.instructions > 0 && limits.memory_bytes >= (std::size_t{1} << 20));
    std::string text = readTextFile(path, path + ": ");
    if (text.starts_with("#")) text.erase(0, text.find('\n'));  // a #! line, as Lua's own loader skips
    budget_.memory_limit = limits.memory_bytes;
    budget_.instruction_limit = limits.instructions;
    lua_state_.reset(lua_newstate(&allocate, &budget_));
    if (!lua_state_) throw std::bad_alloc();
    lua_State* L = lua_state_.get();
    startCall();
    if (const std::optional<Failure> failure = call(&openSandbox)) {
      throw std::runtime_error(fmt::format("{}: cannot open the Lua libraries: {}", path_, failure->message));
    }
    // The chunk is named by the file's name, which Lua's messages keep whole (a path it cuts to
    // LUA_IDSIZE); describe() gives them the path again.
    const std::string chunkname = "@" + chunk_name_;
    const int status = luaL_loadbufferx(L, text.data(), text.size(), chunkname.c_str(), "t");
    if (status != LUA_OK) throw InputError(describe(popFailure(status), "compiling"));
    startCall();
    const int run = lua_pcall(L, 0, 0, 0);
    if (run != LUA_OK || budget_.instructions_spent) throw InputError(describe(popFailure(run), "running its chunk"));
    if (const std::optional<Failure> failure = call(&checkPlay)) {
      throw InputError(describe(*failure, "running its chunk"));
    }
  }

  std::string_view name() const override { return name_; }

  std::vector<RobotOrder> decide(const WorldState& state) override {
    phase_ = phases_.update(state);
    const FrameScope frame(*this, state);
    keeper_ = keeperOf(state, context_.side.us);
    their_keeper_ = keeperOf(state, opponentOf(context_.side.us));
    orders_.fill(std::nullopt);
    startCall();
    const std::optional<Failure> failure = call(&runFrame);
    if (failure || budget_.instructions_spent) {
      const std::string message = describe(failure.value_or(Failure{}), "playing");
      throw PlayError(fmt::format("{} (play() at t = {:.2f} s)", message, state.t));
    }
    std::vector<RobotOrder> orders;
    if (phase_ == GamePhase::kHalt) return orders;
    const SkillContext& c = context_;
    for (const RobotState& r : state.robots) {
      if (r.team != c.side.us) continue;
      std::optional<RobotOrder>& given = orders_[static_cast<std::size_t>(r.id)];
      // Where the ball is to be kept clear of, a robot the play left without an order gets out of the way.
      if (!given && keepAway() && state.ball) {
        given = moveTo(state, r, r.pos, r.orientation, c.field, c.side, c.robot, c.params, limitsFor(r.id));
      }
      if (!given) continue;
      RobotOrder o = *given;
      // The rules once more, whatever a skill gave: no kick and no dribbler (a ball held is kept
      // close) but where we may touch the ball, the kick's cap, the STOP speed.
      o.kick_speed = mayTouch() && o.kick_speed > 0 ? kickSpeedWithin(context_, r, o, o.kick_speed) : 0.0;
      o.dribbler = o.dribbler && mayTouch();
      if (phase_ == GamePhase::kStop && o.v_F.norm() > c.params.stop_speed) o.v_F *= c.params.stop_speed / o.v_F.norm();
      orders.push_back(o);
    }
    return orders;
  }

 private:
  /// The state the skills read, from decide's start to its end (whichever way it ends); none outside.
  class FrameScope {
   public:
    FrameScope(LuaPlayAi& ai, const WorldState& state) : ai_(ai) { ai_.state_ = &state; }
    ~FrameScope() { ai_.state_ = nullptr; }
    FrameScope(const FrameScope&) = delete;
    FrameScope& operator=(const FrameScope&) = delete;

   private:
    LuaPlayAi& ai_;
  };

  // The C functions Lua calls: the AI is their first argument (call) or their upvalue (the skills).
  static LuaPlayAi& argumentAi(lua_State* L) { return *static_cast<LuaPlayAi*>(lua_touserdata(L, 1)); }
  static LuaPlayAi& upvalueAi(lua_State* L) { return *static_cast<LuaPlayAi*>(lua_touserdata(L, lua_upvalueindex(1))); }

  /// The sandbox's libraries and the skills (the file's header).
  static int openSandbox(lua_State* L) {
    LuaPlayAi& ai = argumentAi(L);
    luaL_requiref(L, LUA_GNAME, luaopen_base, 1);
    luaL_requiref(L, LUA_MATHLIBNAME, luaopen_math, 1);
    luaL_requiref(L, LUA_STRLIBNAME, luaopen_string, 1);
    luaL_requiref(L, LUA_TABLIBNAME, luaopen_table, 1);
    lua_settop(L, 1);
    lua_pushnil(L);
    lua_setglobal(L, "dofile");
    lua_pushnil(L);
    lua_setglobal(L, "loadfile");
    lua_getglobal(L, "load");
    lua_pushcclosure(L, &loadText, 1);
    lua_setglobal(L, "load");
    lua_pushcfunction(L, &printToStderr);
    lua_setglobal(L, "print");
    static constexpr std::array<const char*, 5> kStringRemoved = {"dump", "find", "match", "gmatch", "gsub"};
    lua_getglobal(L, LUA_STRLIBNAME);
    for (const char* name : kStringRemoved) {
      lua_pushnil(L);
      lua_setfield(L, -2, name);
    }
    lua_pop(L, 1);
    lua_getglobal(L, LUA_MATHLIBNAME);
    lua_getfield(L, -1, "randomseed");
    lua_pushinteger(L, 0);
    lua_call(L, 1, 0);
    lua_pop(L, 1);

    static constexpr std::array<luaL_Reg, 8> kSkills = {{{"move_to", &skillMoveTo},
                                                         {"kick_to", &skillKickTo},
                                                         {"pass", &skillPass},
                                                         {"shoot", &skillShoot},
                                                         {"receive", &skillReceive},
                                                         {"goalie", &skillGoalie},
                                                         {"stop", &skillStop},
                                                         {nullptr, nullptr}}};
    lua_createtable(L, 0, static_cast<int>(kSkills.size()));
    lua_pushlightuserdata(L, &ai);
    luaL_setfuncs(L, kSkills.data(), 1);
    setNumber(L, "max_kick_speed", ai.context_.params.max_kick_speed);
    lua_setglobal(L, "ssl");
    return 0;
  }

  static int checkPlay(lua_State* L) {
    if (lua_getglobal(L, "play") != LUA_TFUNCTION) return luaL_error(L, "defines no global function play(world)");
    return 0;
  }

  static int runFrame(lua_State* L) {
    LuaPlayAi& ai = argumentAi(L);
    if (lua_getglobal(L, "play") != LUA_TFUNCTION) return luaL_error(L, "the global play is no longer a function");
    ai.pushWorld(L);
    lua_call(L, 1, 0);
    return 0;
  }

  // The skills: their arguments checked first (a bad one is a Lua error at the play's line), then the
  // C++ skill, whose exception, if any, becomes a Lua error.

  static int skillMoveTo(lua_State* L) {
    LuaPlayAi& ai = frameAi(L);
    const int id = checkId(L, 1);
    const Vec2 target(checkFinite(L, 2), checkFinite(L, 3));
    const bool has_heading = !lua_isnoneornil(L, 4);
    const double heading = has_heading ? checkFinite(L, 4) : 0.0;
    return skillResult(L, [&] { return ai.moveSkill(id, target, has_heading, heading); });
  }

  static int skillKickTo(lua_State* L) {
    LuaPlayAi& ai = frameAi(L);
    const int id = checkId(L, 1);
    const Vec2 aim(checkFinite(L, 2), checkFinite(L, 3));
    const double speed = checkFinite(L, 4);
    if (speed < 0) return luaL_argerror(L, 4, "a kick speed >= 0 expected");
    return skillResult(L, [&] {
      const RobotState* self = ai.ours(id);
      return self != nullptr && ai.kickSkill(*self, aim, speed);
    });
  }

  static int skillPass(lua_State* L) {
    LuaPlayAi& ai = frameAi(L);
    const int id = checkId(L, 1);
    const int receiver_id = checkId(L, 2);
    return skillResult(L, [&] {
      const RobotState* self = ai.ours(id);
      const RobotState* receiver = ai.ours(receiver_id);
      if (self == nullptr || receiver == nullptr || !ai.state_->ball) return false;
      const StrategyParams& params = ai.context_.params;
      const double length = (receiver->pos - ai.state_->ball->pos).norm();
      const double speed = std::min(params.max_kick_speed, params.min_pass_kick_speed + params.pass_kick_speed * length);
      return ai.kickSkill(*self, receiver->pos, speed);
    });
  }

  static int skillShoot(lua_State* L) {
    LuaPlayAi& ai = frameAi(L);
    const int id = checkId(L, 1);
    return skillResult(L, [&] {
      const RobotState* self = ai.ours(id);
      if (self == nullptr || !ai.state_->ball) return false;
      const SkillContext& c = ai.context_;
      const Vec2 aim = bestShot(*ai.state_, c.side.us, ai.state_->ball->pos, c.field, c.side).first;
      return ai.kickSkill(*self, aim, c.params.max_kick_speed);
    });
  }

  static int skillReceive(lua_State* L) {
    LuaPlayAi& ai = frameAi(L);
    const int id = checkId(L, 1);
    const bool has_wait = !lua_isnoneornil(L, 2);
    const Vec2 wait = has_wait ? Vec2(checkFinite(L, 2), checkFinite(L, 3)) : Vec2::Zero();
    return skillResult(L, [&] {
      const RobotState* self = ai.ours(id);
      if (self == nullptr) return false;
      const Vec2 spot = ai.kickoffTarget(has_wait ? wait : self->pos);
      ai.give(receiveBall(ai.context_, *ai.state_, *self, spot, ai.limitsFor(id)));
      return true;
    });
  }

  static int skillGoalie(lua_State* L) {
    LuaPlayAi& ai = frameAi(L);
    const int id = checkId(L, 1);
    return skillResult(L, [&] {
      const RobotState* self = ai.ours(id);
      if (self == nullptr) return false;
      const SkillContext& c = ai.context_;
      const Vec2 spot = goalieSpot(ai.state_->ball, c.field, c.side);
      const double heading = ai.state_->ball ? headingOf(ai.state_->ball->pos - self->pos) : self->orientation;
      ai.give(moveTo(*ai.state_, *self, spot, heading, c.field, c.side, c.robot, c.params, ai.limitsFor(id)));
      return true;
    });
  }

  static int skillStop(lua_State* L) {
    LuaPlayAi& ai = frameAi(L);
    const int id = checkId(L, 1);
    return skillResult(L, [&] {
      if (ai.ours(id) == nullptr) return false;
      RobotOrder o;
      o.id = id;
      ai.give(o);
      return true;
    });
  }

  /// The skill's AI; an error when called outside play() (from the file's chunk, say).
  static LuaPlayAi& frameAi(lua_State* L) {
    LuaPlayAi& ai = upvalueAi(L);
    if (ai.state_ == nullptr) luaL_error(L, "the ssl skills give orders only within play(world)");
    return ai;
  }

  /// Runs `skill` (true: an order given), pushing its result; its exception becomes a Lua error.
  template <class Skill>
  static int skillResult(lua_State* L, const Skill& skill) {
    char message[kMessageChars] = "";
    int given = 0;
    try {
      given = skill() ? 1 : 0;
    } catch (const std::exception& e) {
      std::snprintf(message, sizeof message, "%s", e.what());
      given = -1;
    }
    if (given < 0) return luaL_error(L, "%s", message);
    lua_pushboolean(L, given);
    return 1;
  }

  /// The world table of the header.
  void pushWorld(lua_State* L) const {
    const WorldState& s = *state_;
    const SkillContext& c = context_;
    lua_createtable(L, 0, 10);
    setNumber(L, "t", s.t);
    const std::string_view phase = toString(phase_);
    lua_pushlstring(L, phase.data(), phase.size());
    lua_setfield(L, -2, "phase");
    if (s.referee) {
      lua_pushlstring(L, s.referee->command.data(), s.referee->command.size());
      lua_setfield(L, -2, "command");
    }
    lua_pushstring(L, c.side.us == TeamColor::kBlue ? "blue" : "yellow");
    lua_setfield(L, -2, "color");
    if (s.ball) {
      lua_createtable(L, 0, 4);
      setNumber(L, "x", s.ball->pos.x());
      setNumber(L, "y", s.ball->pos.y());
      setNumber(L, "vx", s.ball->vel.x());
      setNumber(L, "vy", s.ball->vel.y());
      lua_setfield(L, -2, "ball");
    }
    pushRobots(L, c.side.us, keeper_);
    lua_setfield(L, -2, "us");
    pushRobots(L, opponentOf(c.side.us), their_keeper_);
    lua_setfield(L, -2, "them");
    pushPoint(L, c.side.ownGoal(c.field));
    lua_setfield(L, -2, "goal_ours");
    pushPoint(L, c.side.opponentGoal(c.field));
    lua_setfield(L, -2, "goal_theirs");
    lua_createtable(L, 0, 9);
    setNumber(L, "length", c.field.length);
    setNumber(L, "width", c.field.width);
    setNumber(L, "goal_width", c.field.goal_width);
    setNumber(L, "goal_depth", c.field.goal_depth);
    setNumber(L, "defense_depth", c.field.defense_depth);
    setNumber(L, "defense_width", c.field.defense_width);
    setNumber(L, "center_circle_radius", c.field.center_circle_radius);
    setNumber(L, "robot_radius", c.field.robot_radius);
    setNumber(L, "ball_radius", c.field.ball_radius);
    lua_setfield(L, -2, "field");
  }

  /// The robots of `team`, by id, as an array.
  void pushRobots(lua_State* L, TeamColor team, int keeper) const {
    std::array<const RobotState*, kMaxRobotId + 1> robots{};
    std::size_t n = 0;
    for (const RobotState& r : state_->robots)
      if (r.team == team && n < robots.size()) robots[n++] = &r;
    std::sort(robots.begin(), robots.begin() + static_cast<std::ptrdiff_t>(n),
              [](const RobotState* a, const RobotState* b) { return a->id < b->id; });
    lua_createtable(L, static_cast<int>(n), 0);
    for (std::size_t k = 0; k < n; ++k) {
      const RobotState& r = *robots[k];
      lua_createtable(L, 0, 7);
      lua_pushinteger(L, r.id);
      lua_setfield(L, -2, "id");
      setNumber(L, "x", r.pos.x());
      setNumber(L, "y", r.pos.y());
      setNumber(L, "vx", r.vel.x());
      setNumber(L, "vy", r.vel.y());
      setNumber(L, "theta", r.orientation);
      lua_pushboolean(L, r.id == keeper);
      lua_setfield(L, -2, "goalie");
      lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
    }
  }

  const RobotState* ours(int id) const {
    for (const RobotState& r : state_->robots)
      if (r.team == context_.side.us && r.id == id) return &r;
    return nullptr;
  }

  void give(const RobotOrder& order) { orders_[static_cast<std::size_t>(order.id)] = order; }

  bool mayTouch() const { return phase_ == GamePhase::kPlay || phase_ == GamePhase::kOurRestart; }
  /// STOP, their kick-off and their restarts: our robots keep the ball's clearance.
  bool keepAway() const {
    return phase_ == GamePhase::kStop || phase_ == GamePhase::kTheirRestart || phase_ == GamePhase::kTheirKickoff;
  }
  bool kickoff() const { return phase_ == GamePhase::kOurKickoff || phase_ == GamePhase::kTheirKickoff; }

  /// The motion's limits for robot `id` in this phase (ssltool_ai.cpp's).
  MotionLimits limitsFor(int id) const {
    MotionLimits limits;
    limits.v_max = phase_ == GamePhase::kStop ? context_.params.stop_speed : context_.robot.v_max;
    limits.robot_clearance = context_.params.robot_clearance;
    limits.ball_clearance = keepAway() ? context_.params.stop_ball_clearance + context_.field.robot_radius : 0.0;
    limits.avoid_defense_area = id != keeper_;
    return limits;
  }

  /// A move's target at a kick-off: in our half, outside the centre circle.
  Vec2 kickoffTarget(const Vec2& target) const {
    return kickoff() ? kickoffSpot(target, context_.field, context_.side, kKickoffMargin_m) : target;
  }

  bool moveSkill(int id, const Vec2& target, bool has_heading, double heading) {
    const RobotState* self = ours(id);
    if (self == nullptr) return false;
    const SkillContext& c = context_;
    const double h = has_heading ? heading : state_->ball ? headingOf(state_->ball->pos - self->pos) : self->orientation;
    give(moveTo(*state_, *self, kickoffTarget(target), h, c.field, c.side, c.robot, c.params, limitsFor(id)));
    return true;
  }

  /// kickThrough towards `aim` at `speed` where the game lets `self` touch the ball; else behind the
  /// ball on the kick line (the C++ attacker's wait, ssltool_ai.cpp).
  bool kickSkill(const RobotState& self, const Vec2& aim, double speed) {
    if (!state_->ball) return false;
    const SkillContext& c = context_;
    MotionLimits limits = limitsFor(self.id);
    const Vec2 ball = state_->ball->pos;
    const bool ball_in_our_area = self.id != keeper_ && inDefenseArea(ball, c.field, c.side, true, c.field.robot_radius);
    if (mayTouch() && !ball_in_our_area) {
      give(kickThrough(c, *state_, self, aim, std::min(speed, c.params.max_kick_speed), limits));
      return true;
    }
    give(waitBehindBall(c, *state_, self, aim, phase_, limits));
    return true;
  }

  /// A new call of Lua code: its instructions counted from zero.
  void startCall() {
    lua_sethook(lua_state_.get(), &countHook, LUA_MASKCOUNT, kHookPeriod);
    budget_.instructions = 0;
    budget_.instructions_spent = false;
    budget_.where[0] = '\0';
  }

  /// Runs `f` protected, the AI its argument.
  std::optional<Failure> call(lua_CFunction f) {
    lua_State* L = lua_state_.get();
    lua_pushcfunction(L, f);
    lua_pushlightuserdata(L, this);
    const int status = lua_pcall(L, 1, 0, 0);
    if (status == LUA_OK) return std::nullopt;
    return popFailure(status);
  }

  /// The error a failed pcall left on the stack (the stack emptied).
  Failure popFailure(int status) {
    lua_State* L = lua_state_.get();
    Failure failure{status, ""};
    if (status != LUA_OK) {
      const int type = lua_type(L, -1);
      failure.message = type == LUA_TSTRING ? std::string(lua_tostring(L, -1))
                                            : fmt::format("(an error object that is a {} value)", lua_typename(L, type));
    }
    lua_settop(L, 0);
    return failure;
  }

  /// The message of a failure (or of the instructions spent) while `doing`, naming the file.
  std::string describe(const Failure& failure, std::string_view doing) const {
    if (budget_.instructions_spent) {
      return fmt::format("{}: more than {} instructions while {}", located(budget_.where), limits_.instructions, doing);
    }
    if (failure.status == LUA_ERRMEM) {
      return fmt::format("{}: more than {:g} MiB of memory while {}", path_,
                         static_cast<double>(limits_.memory_bytes) / (1 << 20), doing);
    }
    return located(failure.message);
  }

  /// A Lua message with the file's path: "name:line: ..." (Lua's, where it knows the place) as
  /// "path:line: ...", any other prefixed by "path: ".
  std::string located(std::string_view message) const {
    if (message.starts_with(chunk_name_ + ":")) return path_ + std::string(message.substr(chunk_name_.size()));
    if (message.empty()) return path_;
    return fmt::format("{}: {}", path_, message);
  }

  std::string path_, name_, chunk_name_;
  SkillContext context_;
  LuaPlayLimits limits_;
  GamePhaseTracker phases_;
  // This frame's (decide), for the skills.
  const WorldState* state_ = nullptr;
  GamePhase phase_ = GamePhase::kHalt;
  int keeper_ = -1, their_keeper_ = -1;
  std::array<std::optional<RobotOrder>, kMaxRobotId + 1> orders_{};
  Budget budget_;
  std::unique_ptr<lua_State, StateCloser> lua_state_;  // last: closed first, the rest still alive
};

}  // namespace

std::unique_ptr<TeamAi> makeLuaPlayAi(const std::string& path, const TeamSide& side, const FieldGeometry& field,
                                      const RobotParams& robot, const StrategyParams& params,
                                      const PassParams& pass, const LuaPlayLimits& limits) {
  return std::make_unique<LuaPlayAi>(path, side, field, robot, params, pass, limits);
}

}  // namespace ssl
