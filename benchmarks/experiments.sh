#!/usr/bin/env bash
# The learning runs behind docs/results.md, in the order they were run on the 2-core machine.
# Each line is resumable: finished trials (done.json) are skipped. Then: python benchmarks/plot_results.py
set -euo pipefail
cd "$(dirname "$0")/.."
PY=.venv/bin/python
G="$PY benchmarks/run_grid.py --out runs/grid"

$G --tasks sb3_plan/PointFourRooms-v0 --variants planned plain --seeds 0 1 2 --steps 60000 --eval-freq 10000 --eval-episodes 10
$G --tasks sb3_plan/FetchStack1-v0 --variants planned plain --seeds 0 --steps 150000 --eval-freq 10000 --eval-episodes 20
$G --tasks sb3_plan/FetchStack2-v0 sb3_plan/FetchStack3-v0 --variants planned --kappas 0 --seeds 0 --steps 100000 --eval-freq 20000 --eval-episodes 10
$G --tasks sb3_plan/FetchStack2-v0 --variants single_subgoal --kappas 0 --seeds 0 --steps 100000 --eval-freq 20000 --eval-episodes 10 &
$G --tasks sb3_plan/FetchStack2-v0 --variants planned --kappas 0.04 --seeds 0 --steps 100000 --eval-freq 20000 --eval-episodes 10 &
wait

# Session 2 (two streams of one trial each, --num-cpus 1 per stream; trials from here on checkpoint and resume).
# The switch-step pair on FetchStack2, seeds 1 and 2 (seed 0 above):
$G --num-cpus 1 --tasks sb3_plan/FetchStack2-v0 --variants single_subgoal planned --seeds 1 2 --steps 60000 --eval-freq 20000 --eval-episodes 10 &
# FetchPickAndPlace through the planner: the single-subgoal buffer (stopped at 150k), then the default to 200k, extended to 300k
( $G --num-cpus 1 --tasks FetchPickAndPlace-v4 --variants single_subgoal --seeds 0 --steps 200000 --eval-freq 10000 --eval-episodes 20 || true
  $G --num-cpus 1 --tasks FetchPickAndPlace-v4 --variants planned --seeds 0 --steps 200000 --eval-freq 10000 --eval-episodes 20
  $G --num-cpus 1 --tasks FetchPickAndPlace-v4 --variants planned --seeds 0 --steps 300000 --eval-freq 10000 --eval-episodes 20
  # Runs from here on were made while re-grounding was the code's default (commits 58ec2b9..410cd97);
  # it is now the option reground_reached (off), so they carry --wrapper-kwargs reground_reached=true
  # here; their committed logs are labelled planned+reground.
  $G --num-cpus 1 --tasks FetchPickAndPlace-v4 --variants planned --wrapper-kwargs reground_reached=true --seeds 0 --steps 200000 --eval-freq 10000 --eval-episodes 20
  $G --num-cpus 1 --tasks sb3_plan/FetchToolUse-v0 --variants planned --wrapper-kwargs reground_reached=true --seeds 0 --steps 150000 --eval-freq 10000 --eval-episodes 20
  $G --num-cpus 1 --tasks sb3_plan/FetchToolUse-v0 --variants planned --wrapper-kwargs reground_reached=true --seeds 0 --steps 220000 --eval-freq 10000 --eval-episodes 20 ) &
wait
( $G --num-cpus 1 --tasks sb3_plan/AntFourRooms-v0 --variants planned --wrapper-kwargs reground_reached=true --seeds 0 --steps 70000 --eval-freq 7000 --eval-episodes 5
  $G --num-cpus 1 --tasks FetchPickAndPlace-v4 --variants planned --wrapper-kwargs reground_reached=true --kappas 0.06 --seeds 0 --steps 200000 --eval-freq 10000 --eval-episodes 20
  $G --num-cpus 1 --tasks sb3_plan/AntFourRooms-v0 --variants planned --wrapper-kwargs reground_reached=true --seeds 0 --steps 245000 --eval-freq 7000 --eval-episodes 5 )
# Seed 1 of the re-grounding pair, 150k steps, side by side:
$G --num-cpus 1 --tasks FetchPickAndPlace-v4 --variants planned --seeds 1 --steps 150000 --eval-freq 10000 --eval-episodes 20 &
$G --num-cpus 1 --tasks FetchPickAndPlace-v4 --variants planned --wrapper-kwargs reground_reached=true --seeds 1 --steps 150000 --eval-freq 10000 --eval-episodes 20 &
wait
# The traces of docs/results/traces/:
# $PY benchmarks/trace_episode.py --trial runs/grid/FetchPickAndPlace-v4/ddpg-single_subgoal/kappa0/seed0 --checkpoint 150000 --episodes 5
# $PY benchmarks/trace_episode.py --trial runs/grid/FetchPickAndPlace-v4/ddpg-planned/kappa0/seed0 --checkpoint final --episodes 5  (at 200k)

# Session 3. Until commit 806ea5e the zoo configs' DDPG ran SB3's unclamped target critic: every
# command above reproduces its run as it ran only with
#   --hyperparams policy=MultiInputPolicy "policy_kwargs=dict(net_arch=[N, N, N])" --tag unclamped
# (N as in the task's entry). From here on the target critic is clamped to [-T, 0]
# (sb3_plan.policies.TargetBoundedMultiInputPolicy, now the configs' default); these runs name it
# explicitly and carry the tag clipq, so their folders stay apart from the unclamped runs.
CLIP=(--hyperparams policy=sb3_plan.policies.TargetBoundedMultiInputPolicy
      "policy_kwargs=dict(net_arch=[300, 300, 300], target_q_bounds=(-50, 0))" --tag clipq)
$G --num-cpus 2 --tasks FetchPickAndPlace-v4 --seeds 0 1 --steps 300000 "${CLIP[@]}"
$G --num-cpus 1 --tasks FetchPickAndPlace-v4 --seeds 2 --steps 200000 "${CLIP[@]}" &
$G --num-cpus 1 --tasks sb3_plan/FetchStack1-v0 --seeds 0 --steps 200000 "${CLIP[@]}" &
wait
# FetchStack1's clamped run saturated its actor (trace_episode.py --actions): the second trial here
# adds the authors' action penalty too.
$G --num-cpus 1 --tasks FetchPickAndPlace-v4 --variants plain --seeds 1 --steps 200000 "${CLIP[@]}" &
$G --num-cpus 1 --tasks sb3_plan/FetchStack1-v0 --seeds 0 --steps 200000 --hyperparams policy=sb3_plan.policies.TargetBoundedMultiInputPolicy \
  "policy_kwargs=dict(net_arch=[300, 300, 300], target_q_bounds=(-50, 0), action_l2=1.0)" --tag clipq+l2 &
wait
$G --num-cpus 1 --tasks FetchPickAndPlace-v4 --kappas 0.04 --seeds 0 --steps 150000 "${CLIP[@]}" &
$G --num-cpus 1 --tasks FetchPickAndPlace-v4 --seeds 1 --steps 200000 --wrapper-kwargs reground_reached=true "${CLIP[@]}" &
wait
# The traces docs/results/traces/*clipq*: trace_episode.py on these trials; each file's first line is its command.

# PointFourRooms with the clamp, at the 60k budget of its first, unclamped runs:
$G --num-cpus 2 --tasks sb3_plan/PointFourRooms-v0 --variants planned plain --seeds 0 1 2 --steps 60000 --eval-freq 10000 --eval-episodes 10 \
  --hyperparams policy=sb3_plan.policies.TargetBoundedMultiInputPolicy "policy_kwargs=dict(net_arch=[48, 48, 48], target_q_bounds=(-700, 0))" --tag clipq
# Not run yet: the rest of the noise sweep
# $G --tasks sb3_plan/FetchStack2-v0 --variants planned plain --kappas 0 0.01 0.04 0.06 --seeds 0 1 2 --steps 400000
# Run alongside the above, at low priority:
# nice -n 19 $G --out runs/grid_long --tasks sb3_plan/PointFourRooms-v0 --variants planned plain --seeds 0 --steps 200000 --eval-freq 20000 --eval-episodes 10

# Session 4. reach_requires_atoms (a subgoal reached only while the atoms that hold in it hold) on
# FetchPickAndPlace, 3 seeds; FetchStack1 with the paper's 30 % random actions (stopped at 150k), from
# scratch with reach_requires_atoms, and fine-tuned from each seed's pick-and-place agent (--init-from,
# the planned+clipq trials above, and the reach_requires_atoms ones); FetchPickAndPlace at kappa 0.04 with it.
RAND=(--hyperparams policy=sb3_plan.policies.TargetBoundedMultiInputPolicy
      "policy_kwargs=dict(net_arch=[300, 300, 300], target_q_bounds=(-50, 0), random_action_prob=0.3)" --tag clipq+rand30)
CLIP_ONLY=("${CLIP[@]:0:3}")  # CLIP without its --tag
( for seed in 1 0 2; do
    $G --num-cpus 1 --tasks FetchPickAndPlace-v4 --seeds $seed --steps 200000 --wrapper-kwargs reach_requires_atoms=true "${CLIP[@]}"
  done
  # FetchStack1 fine-tuned, with reach_requires_atoms, from these agents at 200k (ran on the other core)
  $G --num-cpus 1 --tasks sb3_plan/FetchStack1-v0 --seeds 1 0 2 --steps 60000 --wrapper-kwargs reach_requires_atoms=true "${CLIP_ONLY[@]}" \
    --tag clipq+from_pnp --init-from 'runs/grid/FetchPickAndPlace-v4/ddpg-planned+reach_requires_atoms=True+clipq/kappa0/seed{seed}'
  $G --num-cpus 1 --tasks FetchPickAndPlace-v4 --seeds 1 --steps 300000 --wrapper-kwargs reach_requires_atoms=true "${CLIP[@]}"
  $G --num-cpus 1 --tasks FetchPickAndPlace-v4 --kappas 0.04 --seeds 0 --steps 150000 --wrapper-kwargs reach_requires_atoms=true "${CLIP[@]}" ) &
( $G --num-cpus 1 --tasks sb3_plan/FetchStack1-v0 --seeds 0 --steps 150000 "${RAND[@]}"
  FROM_PNP=("${CLIP_ONLY[@]}" --tag clipq+from_pnp --init-from 'runs/grid/FetchPickAndPlace-v4/ddpg-planned+clipq/kappa0/seed{seed}')
  $G --num-cpus 1 --tasks sb3_plan/FetchStack1-v0 --seeds 0 --steps 100000 "${FROM_PNP[@]}"
  $G --num-cpus 1 --tasks sb3_plan/FetchStack1-v0 --seeds 0 --steps 150000 --wrapper-kwargs reach_requires_atoms=true "${CLIP[@]}"  # stopped at 150k
  $G --num-cpus 1 --tasks sb3_plan/FetchStack1-v0 --seeds 1 2 --steps 100000 "${FROM_PNP[@]}" ) &
wait
# After these runs the zoo configs' Fetch entries (blocks, tool use) turned reach_requires_atoms on.
# Every command in this file without --wrapper-kwargs reach_requires_atoms=true ran without it; to
# rerun one as it ran, add --wrapper-kwargs reach_requires_atoms=false (its folder then carries that label).
# PointFourRooms with the clamp to 150k (extends the 60k trials of session 3):
$G --num-cpus 2 --tasks sb3_plan/PointFourRooms-v0 --variants planned plain --seeds 0 1 2 --steps 150000 --eval-freq 10000 --eval-episodes 10 \
  --hyperparams policy=sb3_plan.policies.TargetBoundedMultiInputPolicy "policy_kwargs=dict(net_arch=[48, 48, 48], target_q_bounds=(-700, 0))" --tag clipq
# The pick-and-place agents on FetchStack1 before any fine-tuning (docs/results/traces/FetchPickAndPlace-v4_planned+clipq_on_FetchStack1-v0.txt):
# for s in 0 1 2; do $PY benchmarks/trace_episode.py --trial runs/grid/FetchPickAndPlace-v4/ddpg-planned+clipq/kappa0/seed$s \
#   --task-from runs/grid/sb3_plan_FetchStack1-v0/ddpg-planned+clipq/kappa0/seed0 --episodes 50 --summary; done

# Session 5. PointFourRooms with 50 gradient steps per 700-step episode (the configs: 210), planned,
# seeds 0 and 1 (the rest of this grid was stopped: two seeds answered it):
$G --num-cpus 2 --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 --steps 300000 --eval-freq 10000 --eval-episodes 10 \
  --hyperparams policy=sb3_plan.policies.TargetBoundedMultiInputPolicy "policy_kwargs=dict(net_arch=[48, 48, 48], target_q_bounds=(-700, 0))" gradient_steps=50 --tag clipq+gs50
# FetchStack2 started from each seed's FetchStack1 agent (the +from_pnp reach_requires_atoms trials above,
# 60k), widened onto two blocks (--widen fetch_blocks, sb3_plan.transfer), 60k steps of fine-tuning.
# With the task's own discount (gamma 0.99), then with the source's (0.98, clamp [-50, 0]) at three
# learning rates (1e-3 and 3e-4 on seed 0 only; 3e-4 stopped at 35k):
FROM_STACK1=(--tasks sb3_plan/FetchStack2-v0 --eval-freq 5000 --eval-episodes 10 --wrapper-kwargs reach_requires_atoms=true --widen fetch_blocks
  --init-from 'runs/grid/sb3_plan_FetchStack1-v0/ddpg-planned+reach_requires_atoms=True+clipq+from_pnp/kappa0/seed{seed}')
G98="policy_kwargs=dict(net_arch=[480, 480, 480], target_q_bounds=(-50, 0))"
$G --num-cpus 1 --seeds 0 --steps 60000 "${FROM_STACK1[@]}" --tag clipq+from_stack1
$G --num-cpus 1 --seeds 0 --steps 60000 "${FROM_STACK1[@]}" --hyperparams gamma=0.98 "$G98" --tag clipq+g98+from_stack1
$G --num-cpus 1 --seeds 0 --steps 60000 "${FROM_STACK1[@]}" --hyperparams gamma=0.98 learning_rate=3e-4 "$G98" --tag clipq+g98+lr3e-4+from_stack1
LR4=("${FROM_STACK1[@]}" --hyperparams gamma=0.98 learning_rate=1e-4 "$G98" --tag clipq+g98+lr1e-4+from_stack1)
$G --num-cpus 2 --seeds 0 1 2 --steps 60000 "${LR4[@]}"
# The same with the block the goal is about first in the policy's input (sb3_plan.focus.BlockFocusExtractor),
# seeds 0-2 at kappa 0, then seed 0 at kappa 0.04 and 0.06 and seed 1 at 0.04 (0.01 not run):
FOCUS_KWARGS="policy_kwargs=dict(net_arch=[480, 480, 480], target_q_bounds=(-50, 0), features_extractor_class=__import__('sb3_plan.focus', fromlist=['x']).BlockFocusExtractor)"
FOCUS=("${FROM_STACK1[@]}" --hyperparams gamma=0.98 learning_rate=1e-4 "$FOCUS_KWARGS" --tag clipq+g98+lr1e-4+focus+from_stack1)
$G --num-cpus 2 --seeds 0 1 2 --steps 60000 "${FOCUS[@]}"
$G --num-cpus 2 --kappas 0.04 0.06 --seeds 0 --steps 60000 "${FOCUS[@]}"
$G --num-cpus 2 --kappas 0.04 --seeds 1 --steps 60000 "${FOCUS[@]}"
# The FetchStack1 agents on FetchStack2 before fine-tuning (widened as above):
# for s in 0 1 2; do $PY benchmarks/trace_episode.py --trial "runs/grid/sb3_plan_FetchStack1-v0/ddpg-planned+reach_requires_atoms=True+clipq+from_pnp/kappa0/seed$s" \
#   --task-from "runs/grid/sb3_plan_FetchStack2-v0/ddpg-planned+reach_requires_atoms=True+clipq+g98+lr1e-4+from_stack1/kappa0/seed$s" --widen fetch_blocks --episodes 50 --summary; done
# and with the focus extractor (the task trial names the policy):
# for s in 0 1 2; do $PY benchmarks/trace_episode.py --trial "runs/grid/sb3_plan_FetchStack1-v0/ddpg-planned+reach_requires_atoms=True+clipq+from_pnp/kappa0/seed$s" \
#   --task-from "runs/grid/sb3_plan_FetchStack2-v0/ddpg-planned+reach_requires_atoms=True+clipq+g98+lr1e-4+focus+from_stack1/kappa0/seed$s" --widen fetch_blocks --episodes 50 --summary; done
# FetchStack2 from scratch, 60k, the configs' defaults (clamp, reach_requires_atoms), without and with the
# focus extractor, seed 0: the same-budget baselines for the +from_stack1 rows.
$G --num-cpus 1 --tasks sb3_plan/FetchStack2-v0 --seeds 0 --steps 60000 --eval-freq 5000 --eval-episodes 10 --wrapper-kwargs reach_requires_atoms=true --tag clipq &
$G --num-cpus 1 --tasks sb3_plan/FetchStack2-v0 --seeds 0 --steps 60000 --eval-freq 5000 --eval-episodes 10 --wrapper-kwargs reach_requires_atoms=true \
  --hyperparams "policy_kwargs=dict(net_arch=[480, 480, 480], target_q_bounds=(-100, 0), features_extractor_class=__import__('sb3_plan.focus', fromlist=['x']).BlockFocusExtractor)" --tag clipq+focus &
wait

# Session 6. The FetchStack2 noise sweep of the focus variant completed to 3 seeds at every kappa
# (finished trials are skipped), two at a time:
$G --num-cpus 2 --kappas 0.01 0.04 0.06 --seeds 0 1 2 --steps 60000 "${FOCUS[@]}"
# The scripted controllers on noisy observations (docs/results/oracle_noise/), without and with re-planning patience:
# for e in FetchPickAndPlace-v4 sb3_plan/FetchStack1-v0 sb3_plan/FetchStack2-v0; do for k in 0 0.01 0.04 0.06; do for p in 0 5; do
#   $PY benchmarks/oracle.py --env $e --episodes 50 --kappa $k --reach-requires-atoms --replan-patience $p; done; done; done
# The target networks as the paper's code moves them: baselines HER averages them once per episode (polyak
# 0.95 after the episode's updates); tau 0.05 in the configs does it after every gradient step, 15-210x
# faster. tau = 1 - 0.95^(1/gradient_steps) moves them as much per episode: 0.000244 for PointFourRooms'
# 210 gradient steps, 0.00171 for FetchStack2's 30. PointFourRooms to 150k, then on to 300k:
for steps in 150000 300000; do
  $G --num-cpus 2 --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps $steps --eval-freq 10000 --eval-episodes 10 \
    --hyperparams policy=sb3_plan.policies.TargetBoundedMultiInputPolicy "policy_kwargs=dict(net_arch=[48, 48, 48], target_q_bounds=(-700, 0))" tau=0.000244 --tag clipq+tau
done
$G --num-cpus 2 --seeds 0 1 2 --steps 60000 "${FROM_STACK1[@]}" --hyperparams gamma=0.98 learning_rate=1e-4 tau=0.00171 "$FOCUS_KWARGS" --tag clipq+g98+lr1e-4+tau+focus+from_stack1
# Is the loss of the transferred skill a matter of budget? kappa 0 seed 0 of the focus variant, copied at 60k
# (with its replay buffer) into a "+long" variant and extended to 150k (a finished trial continues from
# its own save, so no --init-from):
V=runs/grid/sb3_plan_FetchStack2-v0/ddpg-planned+reach_requires_atoms=True+clipq+g98+lr1e-4+focus+from_stack1
mkdir -p "$V+long/kappa0" && cp -a "$V/kappa0/seed0" "$V+long/kappa0/"
$G --num-cpus 1 --tasks sb3_plan/FetchStack2-v0 --eval-freq 5000 --eval-episodes 10 --wrapper-kwargs reach_requires_atoms=true \
  --seeds 0 --steps 150000 --hyperparams gamma=0.98 learning_rate=1e-4 "$FOCUS_KWARGS" --tag clipq+g98+lr1e-4+focus+from_stack1+long
# Does training the critic alone first keep it? The focus variant with the actor held still for 15k steps, seeds 0-2:
$G --num-cpus 2 --seeds 0 1 2 --steps 60000 "${FROM_STACK1[@]}" --critic-warmup 15000 \
  --hyperparams gamma=0.98 learning_rate=1e-4 "$FOCUS_KWARGS" --tag clipq+g98+lr1e-4+focus+warm15k+from_stack1
# kappa 0.04 with re-planning patience (5 steps), seeds 0-2:
$G --num-cpus 2 --kappas 0.04 --seeds 0 1 2 --tasks sb3_plan/FetchStack2-v0 --steps 60000 --eval-freq 5000 --eval-episodes 10 \
  --wrapper-kwargs reach_requires_atoms=true replan_patience=5 --widen fetch_blocks \
  --init-from 'runs/grid/sb3_plan_FetchStack1-v0/ddpg-planned+reach_requires_atoms=True+clipq+from_pnp/kappa0/seed{seed}' \
  --hyperparams gamma=0.98 learning_rate=1e-4 "$FOCUS_KWARGS" --tag clipq+g98+lr1e-4+focus+from_stack1
