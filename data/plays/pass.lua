-- A pass play for `ssltool run-ai --blue data/plays/pass.lua` (the API: lib/play/lua_play.hpp, and
-- run-ai --help). Robot A, the field player nearest the ball, passes to robot B, the team-mate 1 to
-- 5 m from the ball that stands farthest ahead; B receives the ball, then shoots. The goalie keeps the
-- goal; the others stand. Once the shot is off, or the pass is lost, the play chooses A and B again.
-- What it remembers from one frame to the next is in the locals below.

local step = "pass"  -- "pass" (A kicks to B), "receive" (the ball rolls to B), "shoot" (B shoots)
local A, B           -- the passer's and the receiver's ids
local phase          -- the game phase A and B were chosen in

local function find(robots, id)
  for _, r in ipairs(robots) do
    if r.id == id then return r end
  end
  return nil
end

local function distance(a, b) return math.sqrt((a.x - b.x) ^ 2 + (a.y - b.y) ^ 2) end
local function speed(ball) return math.sqrt(ball.vx ^ 2 + ball.vy ^ 2) end

-- A: the field player nearest the ball; B: of the others 1 to 5 m from the ball, the farthest ahead
-- (the B before kept unless another is 0.3 m farther ahead).
local function choose(world)
  local ball, ahead = world.ball, world.goal_theirs.x > 0 and 1 or -1
  local before = B
  A, B, step = nil, nil, "pass"
  local nearest, farthest = math.huge, -math.huge
  for _, r in ipairs(world.us) do
    if not r.goalie and distance(r, ball) < nearest then A, nearest = r.id, distance(r, ball) end
  end
  for _, r in ipairs(world.us) do
    local d = distance(r, ball)
    local score = ahead * r.x + (r.id == before and 0.3 or 0)
    if not r.goalie and r.id ~= A and d >= 1 and d <= 5 and score > farthest then
      B, farthest = r.id, score
    end
  end
end

function play(world)
  for _, r in ipairs(world.us) do
    if r.goalie then ssl.goalie(r.id) end
  end
  local ball = world.ball
  if ball == nil then return end
  -- A new phase (a stoppage, a restart, play again): choose again (the binding keeps the rules).
  if world.phase ~= phase then phase, A = world.phase, nil end
  local a, b = A and find(world.us, A), B and find(world.us, B)
  if a == nil or (step == "pass" and (b == nil or distance(b, ball) < 0.5 or distance(b, ball) > 6)) then
    choose(world)
    a, b = A and find(world.us, A), B and find(world.us, B)
  end
  if a == nil then return end
  if b == nil then
    ssl.shoot(A)  -- no team-mate to pass to
    return
  end
  if step == "pass" then
    ssl.pass(A, B)
    ssl.receive(B)
    -- The pass is off once the ball runs away from A towards B.
    if speed(ball) > 1 and distance(ball, a) > 0.3 and ball.vx * (b.x - ball.x) + ball.vy * (b.y - ball.y) > 0 then
      step = "receive"
    end
  elseif step == "receive" then
    ssl.receive(B)
    if distance(ball, b) < 0.2 then
      step = "shoot"  -- B has the ball, or it bounced off B: the shot's approach collects it
    elseif speed(ball) < 0.2 then
      choose(world)  -- the pass stopped short of B: lost
    end
  else
    ssl.shoot(B)
    if distance(ball, b) > 1 then choose(world) end  -- the shot is off, or the ball lost
  end
end
