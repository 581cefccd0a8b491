#!/usr/bin/env bash
# The commands behind the current figures and tables of docs/results.md (earlier runs: docs/notebook.md).
# Each line is resumable: finished trials (done.json) are skipped, killed ones resume from their checkpoint.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=.venv/bin/python
G="$PY benchmarks/run_grid.py --out runs/grid"

# Why FetchStack1 is slow from scratch, and which object-centric extractor learns (short DDPG runs, 14-16k steps)
$PY benchmarks/first_subgoal_probe.py --variants stack1 stack1_near pnp --seeds 0 1 2 --steps 14000 \
    --out docs/results/probe/first_subgoal.json
$PY benchmarks/first_subgoal_probe.py --variants pnp --policies entities attention --seeds 0 --steps 16000 \
    --out docs/results/probe/first_subgoal_pnp_extractors_seed0.json
$PY benchmarks/first_subgoal_probe.py --variants pnp --policies attention --seeds 1 2 --steps 16000 \
    --out docs/results/probe/first_subgoal_pnp_attention_seeds12.json

# The object-centric agent (deep set) through a curriculum: FetchPickAndPlace -> FetchStack1 -> FetchStack2,
# each stage from the last one's save, moving on at 90 % (3 evaluations); 3 seeds, one third of a core each
$G --curriculum --entities fetch_blocks --variants entities --tag curriculum --cpus-per-trial 0.66 \
    --tasks FetchPickAndPlace-v4 sb3_plan/FetchStack1-v0 sb3_plan/FetchStack2-v0 --steps 150000 100000 500000 \
    --advance-at 0.9 --seeds 0 1 2

# Free against held subgoal slots (PlannerSubgoalWrapper(subgoal_slots=...)): FetchPickAndPlace, the MLP, 3 seeds;
# the held twin is the default's earlier runs, ddpg-planned+reach_requires_atoms=True+clipq in the logs
$G --num-cpus 3 --tasks FetchPickAndPlace-v4 --variants planned --seeds 0 1 2 --steps 150000 --wrapper-kwargs subgoal_slots=free

# Why PointFourRooms unlearns: the discount of a 50-step horizon (0.98, clamp -50) for DDPG (run to 300k, killed
# near 100k, resumed from the 100k checkpoints to 200k), TD3 with DDPG's settings (gamma 1 - 1/700; stopped at 100k),
# and the first with 256x3 networks (stopped at 160k); 3 seeds each, evaluations of 10 episodes every 10k steps as
# the earlier DDPG runs. gamma 0.98 is now the zoo's for the point's rooms: the first is the planned entry as it is.
$G --num-cpus 3 --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps 200000 --eval-freq 10000 \
    --eval-episodes 10 --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[48, 48, 48], target_q_bounds=(-50, 0))" --tag g98
# (TD3 ran the zoo's entry of its day, gamma 1 - 1/700; today that takes --hyperparams gamma=0.99857
# "policy_kwargs=dict(net_arch=[48, 48, 48], target_q_bounds=(-700, 0))" and a --tag)
$G --num-cpus 3 --algo td3 --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps 300000 \
    --eval-freq 10000 --eval-episodes 10
$G --num-cpus 3 --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps 200000 --eval-freq 10000 \
    --eval-episodes 10 --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[256, 256, 256], target_q_bounds=(-50, 0))" --tag g98+wide

# Why the point still unlearns with gamma 0.98 (2026-12-16; 20-episode evaluations every 10k; 3-9 trainings at a time on
# the 2 cores). In order: (1) episodes that end at the goal (PointMaze's continuing_task=False), training every 10 steps
# to keep 3 gradient steps per 10 env steps (stopped at 60-70k); (2) HER's future goals drawn from the next 50 steps
# (WindowedHerReplayBuffer, sb3_plan/replay.py at commit 1969c85, removed after), planned and plain (stopped at
# 60-70k); (3) the authors' exploration and action penalty (30 % random actions, action_l2 1; stopped at 80k); plain HER
# with the zoo's gamma 0.98, beside the planned g98 runs (200k); (4) CAPS's smoothness term in the actor's objective
# (sb3_plan.policies' action_smoothness at commit bd1e27c, removed after), against the two-step oscillation the collapsed
# agents were traced in (stopped at 60k)
$G --num-cpus 3 --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps 200000 --eval-freq 10000 \
    --env-kwargs continuing_task=false --hyperparams "train_freq=[10, step]" gradient_steps=3 --tag episodic
WINDOW=("replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).WindowedHerReplayBuffer"
        "replay_buffer_kwargs=dict(goal_selection_strategy='future', n_sampled_goal=4, future_window=50)")
$G --num-cpus 3 --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps 200000 --eval-freq 10000 \
    --hyperparams "${WINDOW[@]}" --tag window50
$G --num-cpus 3 --tasks sb3_plan/PointFourRooms-v0 --variants plain --seeds 0 1 2 --steps 200000 --eval-freq 10000 \
    --hyperparams "${WINDOW[@]}" --tag window50
$G --num-cpus 3 --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps 200000 --eval-freq 10000 \
    --hyperparams "policy_kwargs=dict(net_arch=[48, 48, 48], target_q_bounds=(-50, 0), action_l2=1.0, random_action_prob=0.3)" \
    --tag g98+rand30+l2
$G --num-cpus 3 --tasks sb3_plan/PointFourRooms-v0 --variants plain --seeds 0 1 2 --steps 200000 --eval-freq 10000 \
    --hyperparams gamma=0.98 --tag g98
$G --num-cpus 3 --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps 150000 --eval-freq 10000 \
    --hyperparams "policy_kwargs=dict(net_arch=[48, 48, 48], target_q_bounds=(-50, 0), action_smoothness=1.0, smoothness_std=0.1)" \
    --tag g98+smooth
# The collapsed episodic agent at 50k, every 25th step (docs/results/traces/PointFourRooms-v0_planned+episodic_seed1_50k.txt)
$PY benchmarks/trace_episode.py --trial runs/grid/sb3_plan_PointFourRooms-v0/ddpg-planned+episodic/kappa0/seed1 \
    --checkpoint 50000 --episodes 6 --positions 25

# FetchStack1 from scratch with the object-centric agent (deep set), 300k (stopped at 150k), beside the point runs above
$G --num-cpus 3 --tasks sb3_plan/FetchStack1-v0 --variants entities --seeds 0 1 2 --steps 300000

# Throughput of each policy, planned and plain, on an otherwise idle machine
$PY benchmarks/throughput.py --env sb3_plan/FetchStack2-v0 --steps 6000 --out docs/results/throughput.json

# Logs into docs/results/logs/, the curves, summary.json. runs/stopped_grid/ held the stopped runs of the
# extractor with one attention layer (then its default; now EntityExtractor(attention_layers=1)), whose
# committed logs are docs/results/logs/*/ddpg-attention*; a rerun would pass that in --hyperparams policy_kwargs.
$PY benchmarks/plot_results.py --runs runs/grid runs/stopped_grid --unfinished --figures docs/results/figures.yml

# Session 10 (2026-12-16). FetchStack1 from scratch, the MLP, trained with FetchPickAndPlace's targets (half of them up
# to 0.45 m in the air, none kept 0.1 m from the block) and evaluated on FetchStack1's own; SAC with DDPG's networks
# and update ratio on PointFourRooms (zoo_configs/sac.py), beside it
$G --num-cpus 3 --tasks sb3_plan/FetchStack1-v0 --variants planned --seeds 0 1 2 --steps 300000 \
    --env-kwargs air_target_prob=0.5 target_min_distance=0 --eval-env-kwargs air_target_prob=0 target_min_distance=0.1 \
    --tag pnp_targets
$G --num-cpus 3 --algo sac --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps 200000 --eval-freq 10000
# How each point agent's critic ranks the scripted controller's action among an 11 x 11 grid of actions, at the
# 50k/100k checkpoints of the DDPG/TD3 variants above and of SAC (docs/results/critic_probe/; SAC's 50k ones while it
# ran: a finished trial keeps only its final save, probed with --checkpoint final into *_200000.json)
for v in ddpg-planned+episodic ddpg-planned+window50 ddpg-planned+g98+rand30+l2 ddpg-planned+g98+wide td3-planned sac-planned; do
  for s in 0 1 2; do for c in 50000 100000; do
    T=runs/grid/sb3_plan_PointFourRooms-v0/$v/kappa0/seed$s
    [ -f $T/checkpoints/rl_model_${c}_steps.zip ] && (cd benchmarks && OMP_NUM_THREADS=1 ../$PY critic_probe.py --trial ../$T \
      --checkpoint $c --out ../docs/results/critic_probe/PointFourRooms-v0_${v}_seed${s}_${c}.json)
  done; done
done
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY critic_probe.py --checkpoint final \
  --trial ../runs/grid/sb3_plan_PointFourRooms-v0/sac-planned/kappa0/seed$s \
  --out ../docs/results/critic_probe/PointFourRooms-v0_sac-planned_seed${s}_200000.json); done
# The rank correlation over the DDPG and TD3 checkpoints of success and the controller's rank in the critic
$PY benchmarks/critic_probe.py --summary $(ls docs/results/critic_probe/*.json | grep -v sac-)
# Plain HER with the same SAC, beside it
$G --num-cpus 3 --algo sac --tasks sb3_plan/PointFourRooms-v0 --variants plain --seeds 0 1 2 --steps 200000 --eval-freq 10000
# DDPG deciding every 4th physics step (PointRoomsEnv(action_repeat=4), 175 decisions an episode, 52 gradient steps an
# episode as the zoo's 15 per 50 steps), 60k decisions (343 episodes; +g98's 200k steps are 286), evaluations every 2500
$G --num-cpus 3 --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps 60000 --eval-freq 2500 \
    --env-kwargs action_repeat=4 max_episode_steps=175 --hyperparams gradient_steps=52 --tag repeat4
# The object-centric agent (deep set) with the same training targets, from scratch (stopped at the session's end)
$G --num-cpus 3 --tasks sb3_plan/FetchStack1-v0 --variants entities --seeds 0 1 2 --steps 300000 \
    --env-kwargs air_target_prob=0.5 target_min_distance=0 --eval-env-kwargs air_target_prob=0 target_min_distance=0.1 \
    --tag pnp_targets
# Session 11. FetchStack2 from the lifted-target FetchStack1 MLPs above (their 200k saves, widened; the budget counts
# those 200k): on FetchStack2 alone, and on the one- and two-block mixture that keeps lifted one-block episodes in the
# buffer (FetchStackMix2-v0, evaluated on two blocks only), checkpoints every 25k
SRC='runs/grid/sb3_plan_FetchStack1-v0/ddpg-planned+pnp_targets/kappa0/seed{seed}'
# (the widening, --widen, was removed in session 15: these commands and the trace below run at commit bf8c2e2)
# $G --num-cpus 3 --tasks sb3_plan/FetchStack2-v0 --variants planned --seeds 0 1 2 --steps 800000 --checkpoint-freq 25000 \
#     --init-from "$SRC" --widen fetch_blocks --tag from_pnp_targets
# $G --num-cpus 3 --tasks sb3_plan/FetchStackMix2-v0 --variants planned --seeds 0 1 2 --steps 800000 --checkpoint-freq 25000 \
#     --init-from "$SRC" --widen fetch_blocks --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" \
#     --eval-env-kwargs "counts=[2]" --tag mix_from_pnp_targets
# (run with the MLP mixture entry of sb3_plan.zoo before session 14, when its mixtures became object-centric;
# at 7c813bc the line reruns as it ran)
# (both stopped at 20-30k, the MLP line closed: docs/results.md, session 11). Why the widened MLP stalls: it traced on
# FetchStack2 before any fine-tuning, 10 episodes per seed (docs/results/zero_shot/FetchStack2-v0_widened_*)
# for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --checkpoint 200000 --episodes 10 \
#   --trial ../runs/grid/sb3_plan_FetchStack1-v0/ddpg-planned+pnp_targets/kappa0/seed$s --task sb3_plan/FetchStack2-v0 \
#   --widen fetch_blocks > ../docs/results/zero_shot/FetchStack2-v0_widened_from_FetchStack1_pnp_targets_seed${s}_200000.txt); done
# The object-centric agent with a per-token network that relates each object to the robot (EntityExtractor
# token_layers=(256,), embed_dim=128, robot_context=True; 256x2 heads), FetchStack1 from scratch with the lifted
# targets: DDPG as the zoo's (stopped at 30k: its actor saturated), with the HER authors' action_l2=1, and SAC
X="features_extractor_class=__import__('sb3_plan.extractors', fromlist=['x']).EntityExtractor, features_extractor_kwargs=dict(token_layers=(256,), embed_dim=128, robot_context=True)"
TK="--env-kwargs air_target_prob=0.5 target_min_distance=0 --eval-env-kwargs air_target_prob=0 target_min_distance=0.1"
$G --num-cpus 3 --tasks sb3_plan/FetchStack1-v0 --variants entities --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 $TK \
    --hyperparams "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), $X)" --tag relational+pnp_targets
$G --num-cpus 3 --tasks sb3_plan/FetchStack1-v0 --variants entities --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 $TK \
    --hyperparams "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" --tag relational+l2+pnp_targets
$G --num-cpus 3 --algo sac --tasks sb3_plan/FetchStack1-v0 --variants entities --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 $TK \
    --hyperparams "policy_kwargs=dict(net_arch=[256, 256], $X)" --tag relational+pnp_targets
# The saturated actor of the first (seeds 0, 1 at their 25k checkpoints; seed 2 stopped before its first)
for s in 0 1; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --checkpoint 25000 --episodes 3 --actions \
  --trial ../runs/grid/sb3_plan_FetchStack1-v0/ddpg-entities+relational+pnp_targets/kappa0/seed$s \
  > ../docs/results/traces/FetchStack1-v0_entities+relational+pnp_targets_seed${s}_25000.txt); done
# The relational + action_l2 agent that stayed at 0 % (seed 2), traced at 150k: it grasps and loses the block
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --checkpoint 150000 --episodes 4 --actions \
  --trial ../runs/grid/sb3_plan_FetchStack1-v0/ddpg-entities+relational+l2+pnp_targets/kappa0/seed2 \
  > ../docs/results/traces/FetchStack1-v0_entities+relational+l2+pnp_targets_seed2_150000.txt)

# Session 12. The relational + action_l2 FetchStack1 agents resumed to their 300k budget (the command above, rerun).
# Zero-shot, the 300k agents on FetchStack2 (never trained on two blocks), on their own FetchStack1, and on
# FetchStackMix2's one-block episodes (padded to two blocks, the absent block masked: the features of FetchStack1)
R=runs/grid/sb3_plan_FetchStack1-v0/ddpg-entities+relational+l2+pnp_targets/kappa0
for s in 0 1 2; do (cd benchmarks && for t in FetchStack2-v0 FetchStack1-v0; do OMP_NUM_THREADS=1 ../$PY trace_episode.py \
  --trial ../$R/seed$s --checkpoint final --episodes 20 --task sb3_plan/$t --carry fetch_blocks --summary \
  > ../docs/results/zero_shot/${t}_relational$([ $t = FetchStack2-v0 ] && echo _from_FetchStack1)_seed${s}_300000.txt; done
  OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$R/seed$s --checkpoint final --episodes 20 --carry fetch_blocks \
  --task sb3_plan/FetchStackMix2-v0 --env-kwargs "weights=[1,0]" --summary \
  > ../docs/results/zero_shot/FetchStackMix2-v0_one_block_masked_relational_seed${s}_300000.txt); done
# FetchStack2 from the 300k relational agents carried unchanged (weights, VecNormalize statistics, gamma 0.98 and the
# clamp of a 50-step task), on FetchStackMix2 with lifted one-block episodes, evaluated on two blocks; 1M in all.
# (+mix_from_stack1, run before the object_mask existed, padded absent blocks with zeros: stopped at 10-15k)
SRC='runs/grid/sb3_plan_FetchStack1-v0/ddpg-entities+relational+l2+pnp_targets/kappa0/seed{seed}'
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix2-v0 --variants entities --seeds 0 1 2 --steps 700000 --checkpoint-freq 25000 \
    --init-from "$SRC" --entities fetch_blocks --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" \
    --eval-env-kwargs "counts=[2]" \
    --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" \
    replay_buffer_class=HerReplayBuffer "env_wrapper=[]" --tag relational+l2+masked_mix_from_stack1
# (stopped at 60-65k: the two-block episodes fell to 0-0.2 plan steps). Its critic, and the source's, on FetchStack1
# and FetchStack2 (docs/results/critic/relational_*.json; summary: critic_probe.py --summary docs/results/critic/relational_*)
M=runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+masked_mix_from_stack1/kappa0
for s in 0 1 2; do for t in FetchStack1-v0 FetchStack2-v0; do (cd benchmarks
  OMP_NUM_THREADS=1 ../$PY critic_probe.py --trial ../$R/seed$s --checkpoint final --task sb3_plan/$t --carry fetch_blocks \
    --episodes 4 --levels 5 --out ../docs/results/critic/relational_source_seed${s}_300000_on_$t.json
  for c in 25000 50000; do OMP_NUM_THREADS=1 ../$PY critic_probe.py --trial ../$M/seed$s --checkpoint $c --task sb3_plan/$t \
    --carry fetch_blocks --episodes 4 --levels 5 --out ../docs/results/critic/relational_masked_mix_seed${s}_${c}_on_$t.json; done); done; done
# The same with real samples bootstrapping on their own subgoal (sb3_plan.replay.SubgoalHerReplayBuffer)
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix2-v0 --variants entities --seeds 0 1 2 --steps 700000 --checkpoint-freq 25000 \
    --init-from "$SRC" --entities fetch_blocks --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" \
    --eval-env-kwargs "counts=[2]" \
    --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" \
    "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
    "env_wrapper=[]" --tag relational+l2+subgoal_her+masked_mix_from_stack1
# Its two-block episodes traced at 125k (seed 0): a loop at the grasp, the fingers never close under "o1 on o2"
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --checkpoint 125000 --episodes 3 --positions 1 --carry fetch_blocks \
  --trial ../runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+subgoal_her+masked_mix_from_stack1/kappa0/seed0 \
  --task sb3_plan/FetchStack2-v0 > ../docs/results/traces/FetchStack2-v0_relational+l2+subgoal_her+masked_mix_seed0_125000.txt)
# Plan steps per training episode by block count (the tables of results.md, session 12)
$PY benchmarks/progress_by_count.py --window 20000 runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+*/kappa0/seed*
# The 300k relational FetchStack1 agent traced on FetchStack2 (seed 1, two episodes)
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$R/seed1 --checkpoint final --episodes 2 \
  --task sb3_plan/FetchStack2-v0 --carry fetch_blocks --positions 10 \
  > ../docs/results/zero_shot/FetchStack2-v0_relational_from_FetchStack1_seed1_300000_trace.txt)
# Zero-shot on 2-4 blocks, the 225k agents of the SubgoalHerReplayBuffer arm
T=runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+subgoal_her+masked_mix_from_stack1/kappa0
for s in 0 1 2; do for n in 2 3 4; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$T/seed$s \
  --checkpoint 225000 --episodes 20 --task sb3_plan/FetchStack$n-v0 --carry fetch_blocks --summary \
  > ../docs/results/zero_shot/FetchStack${n}-v0_relational+subgoal_her+masked_mix_seed${s}_225000.txt); done; done
# The masked mixture with SB3's buffer traced at 50k (seed 1): it goes to neither block
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --checkpoint 50000 --episodes 2 --positions 4 --actions \
  --trial ../runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+masked_mix_from_stack1/kappa0/seed1 \
  --task sb3_plan/FetchStack2-v0 --carry fetch_blocks > ../docs/results/traces/FetchStack2-v0_relational+l2+masked_mix_seed1_50000.txt)

# Session 13. What the 225k agents of the SubgoalHerReplayBuffer arm do at the block the plan moves, as observed and
# with the other block masked (docs/results/grasp/), and their two-block episodes with SubgoalObjectMask added unchanged
for s in 0 1 2; do (cd benchmarks
  OMP_NUM_THREADS=1 ../$PY grasp_probe.py --trial ../$T/seed$s --checkpoint 225000 --episodes 20 \
    > ../docs/results/grasp/FetchStackMix2-v0_two_blocks_subgoal_her_seed${s}_225000.md
  OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$T/seed$s --checkpoint 225000 --episodes 20 --summary \
    > ../docs/results/zero_shot/FetchStackMix2-v0_two_blocks_subgoal_her_seed${s}_225000.txt
  OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$T/seed$s --checkpoint 225000 --episodes 20 --summary \
    --add-wrapper sb3_plan.wrappers.SubgoalObjectMask \
    > ../docs/results/zero_shot/FetchStackMix2-v0_two_blocks_subgoal_her+object_focus_seed${s}_225000.txt); done
# The SubgoalHerReplayBuffer mixture from the 300k FetchStack1 agents again, one change each:
# the seed paper's 30 % uniformly random exploring actions (the policy's random_action_prob) ...
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix2-v0 --variants entities --seeds 0 1 2 --steps 700000 --checkpoint-freq 25000 \
    --init-from "$SRC" --entities fetch_blocks --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" \
    --eval-env-kwargs "counts=[2]" \
    --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, random_action_prob=0.3, $X)" \
    "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
    "env_wrapper=[]" --tag relational+l2+subgoal_her+rand30+masked_mix_from_stack1
# ... and the agent attending only the blocks its subgoal is about (sb3_plan.wrappers.SubgoalObjectMask)
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix2-v0 --variants entities --seeds 0 1 2 --steps 700000 --checkpoint-freq 25000 \
    --init-from "$SRC" --entities fetch_blocks --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" \
    --eval-env-kwargs "counts=[2]" \
    --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" \
    "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
    "env_wrapper=[sb3_plan.wrappers.SubgoalObjectMask]" \
    --tag relational+l2+subgoal_her+object_focus+masked_mix_from_stack1
# What the object-focus agents do at their first release of a tower (175k)
F=runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+subgoal_her+object_focus+masked_mix_from_stack1/kappa0
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY release_probe.py --trial ../$F/seed$s --checkpoint 175000 \
  --episodes 20 > ../docs/results/release/FetchStackMix2-v0_object_focus_seed${s}_175000.md); done
# ... and their two-block episodes by plan progress (175k), and the rand30 agents probed at 50k
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F/seed$s --checkpoint 175000 \
  --episodes 20 --summary > ../docs/results/release/FetchStackMix2-v0_object_focus_seed${s}_175000_summary.txt); done
RD=runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+subgoal_her+rand30+masked_mix_from_stack1/kappa0
for s in 0 1 2; do (cd benchmarks
  OMP_NUM_THREADS=1 ../$PY grasp_probe.py --trial ../$RD/seed$s --checkpoint 50000 --episodes 20 \
    > ../docs/results/grasp/FetchStackMix2-v0_two_blocks_subgoal_her+rand30_seed${s}_50000.md
  OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$RD/seed$s --checkpoint 50000 --episodes 20 --summary \
    > ../docs/results/zero_shot/FetchStackMix2-v0_two_blocks_subgoal_her+rand30_seed${s}_50000.txt); done
# Zero-shot on 3 and 4 blocks with the mask, the 300k saves
for s in 0 1 2; do for n in 3 4; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F/seed$s \
  --checkpoint 300000 --episodes 20 --task sb3_plan/FetchStack$n-v0 --carry fetch_blocks --summary \
  --add-wrapper sb3_plan.wrappers.SubgoalObjectMask \
  > ../docs/results/zero_shot/FetchStack${n}-v0_relational+subgoal_her+object_focus_seed${s}_300000.txt); done; done
# Rejected at inference (150k): re-planning on a drifted held slot, at commit 6348169 (removed in 519c451)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F/seed$s --checkpoint 150000 \
  --episodes 20 --summary --env-kwargs replan_on_drift=true); done
# Session 14. The object-focus arm resumed from its 300k saves (the command above, unchanged). Where its failed
# two-block episodes end at 300k, 40 episodes per seed (docs/results/stall/)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$F/seed$s --checkpoint 300000 \
  --episodes 40 > ../docs/results/stall/FetchStackMix2-v0_object_focus_seed${s}_300000.md); done
# The same agents from their 350k saves (650k in all), the block beside the gripper attended too (near=0.09: the
# block under the one it holds, the tower it leaves; SubgoalObjectMask's near option, refuted and removed after
# this test: the two commands run at commit 92b775b), 1M in all: first from the saves with an empty replay buffer
# (+from_object_focus_350k: stopped at 35-40k, 0-55 % while its carrying, unchanged by near, fell apart) ...
OF="$F/seed{seed}"
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix2-v0 --variants entities --seeds 0 1 2 --steps 350000 --checkpoint-freq 25000 \
    --init-from "$OF" --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" \
    --eval-env-kwargs "counts=[2]" \
    --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" \
    "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
    "env_wrapper=[{sb3_plan.wrappers.SubgoalObjectMask: {near: 0.09}}]" \
    --tag relational+l2+subgoal_her+object_focus+near9+from_object_focus_350k
# ... then as a fork of the arm at 350k, its replay buffer included, side by side with the arm itself
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix2-v0 --variants entities --seeds 0 1 2 --steps 700000 --checkpoint-freq 25000 \
    --fork-from "$OF" --fork-at 350000 --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" \
    --eval-env-kwargs "counts=[2]" \
    --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" \
    "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
    "env_wrapper=[{sb3_plan.wrappers.SubgoalObjectMask: {near: 0.09}}]" \
    --tag relational+l2+subgoal_her+object_focus+near9+forked_350k
# The arm and the fork compared at 425k, 40 episodes per seed
K=runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+subgoal_her+object_focus+near9+forked_350k/kappa0
for s in 0 1 2; do (cd benchmarks
  OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$K/seed$s --checkpoint 425000 --episodes 40 \
    > ../docs/results/stall/FetchStackMix2-v0_object_focus+near9_seed${s}_425000.md
  OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$F/seed$s --checkpoint 425000 --episodes 40 \
    > ../docs/results/stall/FetchStackMix2-v0_object_focus_seed${s}_425000.md); done
# The arm at 550k (its furthest saves): where it fails, and zero-shot on 3 and 4 blocks with the mask
for s in 0 1 2; do (cd benchmarks
  OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$F/seed$s --checkpoint 550000 --episodes 40 \
    > ../docs/results/stall/FetchStackMix2-v0_object_focus_seed${s}_550000.md
  for n in 3 4; do OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F/seed$s --checkpoint 550000 --episodes 20 \
    --task sb3_plan/FetchStack$n-v0 --carry fetch_blocks --summary --add-wrapper sb3_plan.wrappers.SubgoalObjectMask \
    > ../docs/results/zero_shot/FetchStack${n}-v0_relational+subgoal_her+object_focus_seed${s}_550000.txt; done); done
# (the stall tables above have no goal-atoms column: it came after them, at session 15)
# Session 15. The arm resumed from its 550k saves to its 700k (1M in all; the object-focus command above, unchanged).
# Where its failed two-block episodes end at 700k, the goal atoms they had and lost included
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$F/seed$s --checkpoint final \
  --episodes 40 > ../docs/results/stall/FetchStackMix2-v0_object_focus_seed${s}_700000.md); done
# The three-block stage: the 1M two-block agents carried unchanged onto the one-to-three-block mixture, the zoo's
# FetchStackMix-v0 entry (the arm's settings and mask), evaluated on three blocks; 300k more, 1.3M in all
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix-v0 --variants entities --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 \
    --init-from "$F/seed{seed}" --entities fetch_blocks --eval-env-kwargs "counts=[3]" --tag from_stack2_1M
# ... and at their first release of a tower (20 episodes per seed)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY release_probe.py --trial ../$F/seed$s --checkpoint final \
  --episodes 20 > ../docs/results/release/FetchStackMix2-v0_object_focus_seed${s}_700000.md); done
# Re-planning only once a change of S has lasted 3 or 5 steps, at inference on the 700k agents (trained with 0),
# 100 two-block episodes per seed (a mixture takes the planner's arguments as env kwargs)
for p in 0 3 5; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F/seed$s \
  --checkpoint final --episodes 100 --summary --env-kwargs replan_patience=$p \
  > ../docs/results/patience/FetchStackMix2-v0_object_focus_seed${s}_700000_patience$p.txt); done; done
# An atom of S kept until its slot is 1.5 or 2 thresholds away (PlannerSubgoalWrapper's atom_hysteresis, added for this
# test and removed after it, refuted: the commands run at commit 4eff183), the same 100 episodes per seed
for h in 1.5 2; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F/seed$s \
  --checkpoint final --episodes 100 --summary --env-kwargs atom_hysteresis=$h \
  > ../docs/results/hysteresis/FetchStackMix2-v0_object_focus_seed${s}_700000_hysteresis$h.txt); done; done
# The final subgoal with the blocks in view (SubgoalObjectMask(held_in_view=True): a goal about no block attends them
# all; added for this test and removed after it, refuted: the fork and its probe run at commit 3829eb5), a fork of the
# arm at its 700k save (beyond the 1M budget: a test of the mechanism), 50k, beside the three-block stage. The rule,
# set before it ran: supported if at 750k the losses under the final subgoal fall from 16 to 6 or fewer of 120 probe
# episodes and at least 238 of the 300 summary episodes succeed (the arm: 223). Stopped at 730-735k for the session's
# end, after the probe at 725k (below) found those losses at 40 of 120; the 750k probes never ran
X="features_extractor_class=__import__('sb3_plan.extractors', fromlist=['x']).EntityExtractor, features_extractor_kwargs=dict(token_layers=(256,), embed_dim=128, robot_context=True)"
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix2-v0 --variants entities --seeds 0 1 2 --steps 750000 --checkpoint-freq 25000 \
    --fork-from "$F/seed{seed}" --fork-at 700000 --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" \
    --eval-env-kwargs "counts=[2]" \
    --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" \
    "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
    "env_wrapper=[{sb3_plan.wrappers.SubgoalObjectMask: {held_in_view: true}}]" \
    --tag relational+l2+subgoal_her+object_focus+held_in_view+forked_700k
HV=runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+subgoal_her+object_focus+held_in_view+forked_700k/kappa0
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$HV/seed$s --checkpoint 725000 \
  --episodes 40 > ../docs/results/stall/FetchStackMix2-v0_object_focus+held_in_view_seed${s}_725000.md); done
# (the three-block stage stopped at 125k, 1.125M in all, for the session's end; the command above resumes it)
# Its 125k agents on three blocks and, in the same padded layout, on two (20 episodes each)
S=runs/grid/sb3_plan_FetchStackMix-v0/ddpg-entities+from_stack2_1M/kappa0
for s in 0 1 2; do (cd benchmarks
  OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$S/seed$s --checkpoint 125000 --episodes 20 --summary \
    --env-kwargs "counts=[3]" > ../docs/results/three_blocks/FetchStackMix-v0_from_stack2_1M_seed${s}_125000_on_3_blocks.txt
  OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$S/seed$s --checkpoint 125000 --episodes 20 --summary \
    --env-kwargs "counts=[1, 2, 3]" "weights=[0, 1, 0]" \
    > ../docs/results/three_blocks/FetchStackMix-v0_from_stack2_1M_seed${s}_125000_on_2_blocks.txt); done
# Plan steps per training episode by block count, the three-block stage
$PY benchmarks/progress_by_count.py --window 25000 runs/grid/sb3_plan_FetchStackMix-v0/ddpg-entities+from_stack2_1M/kappa0/seed*

# Session 16. A placement reached in passing: PlannerSubgoalWrapper(settle_steps=N) moves on only once the subgoal has been
# reached (or its effects held) for more than N steps in a row. At inference on the 1M two-block agents (trained
# without it), 100 two-block episodes per seed, N = 0 (as trained), 2 and 4
for p in 0 2 4; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F/seed$s \
  --checkpoint final --episodes 100 --summary --env-kwargs settle_steps=$p \
  > ../docs/results/settle/FetchStackMix2-v0_object_focus_seed${s}_700000_settle$p.txt); done; done
# ... where their failures end with N = 2 (40 episodes per seed)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$F/seed$s --checkpoint final \
  --episodes 40 --env-kwargs "counts=[2]" settle_steps=2 \
  > ../docs/results/settle/stall_FetchStackMix2-v0_object_focus_seed${s}_700000_settle2.md); done
# ... the three-block stage's 125k and 150k agents on three blocks (50 episodes), and at 150k on four (20, never trained on)
for c in 125000 150000; do for p in 0 2; do for s in 0 1 2; do (cd benchmarks
  OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$S/seed$s --checkpoint $c --episodes 50 --summary \
    --env-kwargs "counts=[3]" settle_steps=$p > ../docs/results/settle/FetchStackMix-v0_from_stack2_1M_seed${s}_${c}_on_3_blocks_settle$p.txt
  if [ $c = 150000 ]; then OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$S/seed$s --checkpoint $c --episodes 20 --summary \
    --task sb3_plan/FetchStack4-v0 --carry fetch_blocks --add-wrapper sb3_plan.wrappers.SubgoalObjectMask \
    --wrapper-kwargs settle_steps=$p > ../docs/results/settle/FetchStack4-v0_from_stack2_1M_seed${s}_${c}_settle$p.txt; fi); done; done; done
# ... and where its three-block failures end at 125k with N = 2 (40 episodes per seed)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$S/seed$s --checkpoint 125000 \
  --episodes 40 --env-kwargs "counts=[3]" settle_steps=2 \
  > ../docs/results/settle/stall_FetchStackMix-v0_from_stack2_1M_seed${s}_125000_on_3_blocks_settle2.md); done
# (the three-block stage stopped at 150k, 1.15M in all, for the runs below. Since session 16 the zoo's mixtures settle and
# lift (sb3_plan.zoo.MIXTURE_PLANNING), so its command above would not resume the same run: the fork below continues it)
# The blocks domain's lift step (lift_from_oX: the gripper rises 10 cm over a block it put down before it moves on), with
# settle_steps=2, at inference on the same agents; progress also counted in the paper's steps (without the lifts)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F/seed$s --checkpoint final \
  --episodes 100 --summary --env-kwargs settle_steps=2 "domain_kwargs={lift: 0.1}" --progress-skipping lift_from_ \
  > ../docs/results/lift/FetchStackMix2-v0_object_focus_seed${s}_700000_settle2_lift0.1.txt); done
for c in 125000 150000; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$S/seed$s \
  --checkpoint $c --episodes 50 --summary --env-kwargs "counts=[3]" settle_steps=2 "domain_kwargs={lift: 0.1}" \
  --progress-skipping lift_from_ > ../docs/results/lift/FetchStackMix-v0_from_stack2_1M_seed${s}_${c}_on_3_blocks_settle2_lift0.1.txt); done; done
# The three-block stage forked at its 150k saves (replay buffer included) and trained on with settle_steps=2 and the lift, to its 300k
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix-v0 --variants entities --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 \
    --fork-from "$S/seed{seed}" --fork-at 150000 \
    --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" settle_steps=2 "domain_kwargs={lift: 0.1}" \
    --eval-env-kwargs "counts=[3]" settle_steps=2 "domain_kwargs={lift: 0.1}" --tag from_stack2_1M+settle2+lift10+forked_150k
# The scripted controllers with settle_steps=2, and with the lift too (50 episodes each; docs/results/oracle_settle/)
for e in FetchStack2-v0 FetchStack3-v0; do (cd benchmarks
  $PY oracle.py --env sb3_plan/$e --episodes 50 --settle-steps 2 > ../docs/results/oracle_settle/oracle_${e}_settle2.json
  $PY oracle.py --env sb3_plan/$e --episodes 50 --settle-steps 2 --domain-kwargs lift=0.1 \
    > ../docs/results/oracle_settle/oracle_${e}_settle2_lift0.1.json); done
# The traces behind the two failure kinds (every step's slots, subgoal and action; the episodes named kept)
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F/seed0 --checkpoint final --episodes 28 \
  --env-kwargs "counts=[2]" --positions 1)  # episodes 12, 25, 27: docs/results/settle/trace_*_seed0_*
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F/seed2 --checkpoint final --episodes 37 \
  --env-kwargs "counts=[2]" settle_steps=2 --positions 1)  # episodes 21, 35: docs/results/settle/trace_*_seed2_*
# The object-focus arm again from the 300k FetchStack1 agents, trained and evaluated with settle_steps=2 (the zoo's
# mixtures since session 16), 700k (1M in all), resumable
SRC='runs/grid/sb3_plan_FetchStack1-v0/ddpg-entities+relational+l2+pnp_targets/kappa0/seed{seed}'
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix2-v0 --variants entities --seeds 0 1 2 --steps 700000 --checkpoint-freq 25000 \
    --init-from "$SRC" --entities fetch_blocks \
    --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" settle_steps=2 \
    --eval-env-kwargs "counts=[2]" settle_steps=2 \
    --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" \
    "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
    "env_wrapper=[sb3_plan.wrappers.SubgoalObjectMask]" \
    --tag relational+l2+subgoal_her+object_focus+settle2+masked_mix_from_stack1

# Session 17. A new checkout holds no runs/ (no saves): the chain starts again from FetchStack1.
# FetchStack1 from scratch, the relational agent of session 11 (+l2+pnp_targets), trained and evaluated with
# settle_steps=2 (stopped at 130k: two seeds hovered over the block; traced below)
X="features_extractor_class=__import__('sb3_plan.extractors', fromlist=['x']).EntityExtractor, features_extractor_kwargs=dict(token_layers=(256,), embed_dim=128, robot_context=True)"
TK="--env-kwargs air_target_prob=0.5 target_min_distance=0 --eval-env-kwargs air_target_prob=0 target_min_distance=0.1"
$G --num-cpus 3 --tasks sb3_plan/FetchStack1-v0 --variants entities --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 $TK \
    --wrapper-kwargs settle_steps=2 \
    --hyperparams "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" --tag relational+l2+pnp_targets
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --checkpoint 125000 --episodes 2 --positions 2 --actions \
  --trial ../runs/grid/sb3_plan_FetchStack1-v0/ddpg-entities+settle_steps=2+relational+l2+pnp_targets/kappa0/seed0 \
  | tail -n +2 > ../docs/results/settle_reach/FetchStack1-v0_settle2_seed0_125000_trace.txt)
# Training episodes by plan progress (0, 1, 2, 3 steps done) in 15k windows, from the committed subgoals.csv logs
for arm in ddpg-entities+relational+l2+pnp_targets ddpg-entities+settle_steps=2+relational+l2+pnp_targets \
    ddpg-entities+settle_actions=move_o+settle_steps=2+relational+l2+pnp_targets; do for lo in 25000 50000 75000 100000; do
  for f in docs/results/logs/sb3_plan_FetchStack1-v0/$arm/kappa0/seed*/subgoals.csv; do
    awk -F, -v lo=$lo -v hi=$((lo + 15000)) 'NR > 1 && $1 > lo && $1 <= hi {c[int($5)]++}
      END {printf "[%d %d %d %d] ", c[0], c[1], c[2], c[3]}' "$f"; done; echo " $arm $lo"; done; done
# The same with only the placements settling (settle_actions=move_o: not the gripper's reach), 300k
$G --num-cpus 3 --tasks sb3_plan/FetchStack1-v0 --variants entities --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 $TK \
    --wrapper-kwargs settle_steps=2 settle_actions=move_o \
    --hyperparams "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" --tag relational+l2+pnp_targets
# Its saves, committed for a later checkout (model and statistics, no replay buffer)
$PY benchmarks/keep_agents.py --seeds 0 1 2 \
    --trial 'runs/grid/sb3_plan_FetchStack1-v0/ddpg-entities+settle_actions=move_o+settle_steps=2+relational+l2+pnp_targets/kappa0/seed{seed}' \
    --out 'docs/results/agents/FetchStack1-v0_relational_settle_placements/seed{seed}'
# The scripted controllers with settling on every action and on the placements only (50 episodes; docs/results/oracle_settle/)
(cd benchmarks && ../$PY oracle.py --env sb3_plan/FetchStack1-v0 --episodes 50 --settle-steps 2 \
  > ../docs/results/oracle_settle/oracle_FetchStack1-v0_settle2.json)
for e in FetchStack1-v0 FetchStack2-v0 FetchStack3-v0; do (cd benchmarks && ../$PY oracle.py --env sb3_plan/$e --episodes 50 \
  --settle-steps 2 --settle-actions move_o > ../docs/results/oracle_settle/oracle_${e}_settle2_move_o.json); done

# Session 18. The two-block arm from session 17's kept FetchStack1 agents, with the zoo's planning (placements
# settling, sb3_plan.zoo.MIXTURE_PLANNING), 700k (1M in all); stopped at the session's end and its saves kept
K='docs/results/agents/FetchStack1-v0_relational_settle_placements/seed{seed}'
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix2-v0 --variants entities --seeds 0 1 2 --steps 700000 --checkpoint-freq 25000 \
    --init-from "$K" --entities fetch_blocks \
    --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" settle_steps=2 settle_actions=move_o \
    --eval-env-kwargs "counts=[2]" settle_steps=2 settle_actions=move_o \
    --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" \
    "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
    "env_wrapper=[sb3_plan.wrappers.SubgoalObjectMask]" --tag relational+l2+subgoal_her+object_focus+settle_placements+masked_mix_from_stack1
# (stopped at 200k of its 700k, 500k in all, to fork the lift arm below)
A=runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+subgoal_her+object_focus+settle_placements+masked_mix_from_stack1/kappa0
# Its 150k agents at inference, 100 two-block episodes per seed (docs/results/stuck/): as trained; with a subgoal that
# stays reached with an atom missing for more than 5 steps planned and grounded again (reground_stuck=5); with the
# slots of atoms that already hold left where they are (keep_holding=true); both. Those two options ran at commit
# 7c3a253 and were removed after (no gain): `git checkout 7c3a253` to rerun these four arms.
for arm in none reground_stuck=5 keep_holding=true "keep_holding=true reground_stuck=5"; do for s in 0 1 2; do
  (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$A/seed$s --checkpoint 150000 --episodes 100 --summary \
    --env-kwargs "counts=[2]" $([ "$arm" != none ] && echo $arm) \
    > ../docs/results/stuck/FetchStackMix2-v0_settle_placements_seed${s}_150000_$(echo "$arm" | tr ' =' '_-').txt); done; done
# ... with the base block placed within 1.5 cm of its target before the plan goes on (the blocks domain's atom thresholds)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$A/seed$s --checkpoint 150000 \
  --episodes 100 --summary --env-kwargs "counts=[2]" "domain_kwargs={thresholds: {'(at_target o1)': 0.015, '(at_target o2)': 0.015}}" \
  > ../docs/results/stuck/FetchStackMix2-v0_settle_placements_seed${s}_150000_at_target_threshold-0.015.txt); done
# ... and where their failures end (40 episodes per seed)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$A/seed$s --checkpoint 150000 \
  --episodes 40 > ../docs/results/stuck/stall_FetchStackMix2-v0_settle_placements_seed${s}_150000.md); done
# The arm forked at 200k (its replay buffer too) with the blocks domain's lift (the gripper rises 10 cm over a block it
# leaves) in training and evaluation; $1: the arguments of the SubgoalObjectMask that keeps the block under the lift in view,
# $2: the tag's part for them, $3: the blocks domain's arguments (default: the lift alone)
lift_fork() {
  local domain=${3:-lift: 0.1}
  $G --num-cpus 3 --tasks sb3_plan/FetchStackMix2-v0 --variants entities --seeds 0 1 2 --steps 700000 --checkpoint-freq 25000 \
    --fork-from "$A/seed{seed}" --fork-at 200000 \
    --env-kwargs "count_env_kwargs={1: {air_target_prob: 0.5, target_min_distance: 0}}" settle_steps=2 settle_actions=move_o "domain_kwargs={$domain}" \
    --eval-env-kwargs "counts=[2]" settle_steps=2 settle_actions=move_o "domain_kwargs={$domain}" \
    --hyperparams gamma=0.98 "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" \
    "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
    "env_wrapper=[{sb3_plan.wrappers.SubgoalObjectMask: {$1}}]" \
    --tag relational+l2+subgoal_her+object_focus+settle_placements+lift10+$2+forked_200k
}
lift_fork "column: 0.12" column12
# (stopped at 225k: every evaluation 0 %; the column from 0 brings the block below a carry into view, see below)
# The arm's seed-0 agent at 200k with the lift at inference under three masks: a copy of the trial whose config.yml
# names the mask's column (docs/results/column/)
for v in "0.0 0.0" "0.12 0.0" "0.12 0.085"; do set -- $v; D=/tmp/col_$1_$2; rm -rf $D; mkdir -p $D
  cp -rs "$(realpath $A/seed0)/checkpoints" $D/; cp $A/seed0/trial.json $A/seed0/init_from.json $D/
  $PY -c "import sys, yaml; c = yaml.safe_load(open('$A/seed0/config.yml')); next(iter(c.values()))['env_wrapper'] = [
    {'sb3_plan.wrappers.SubgoalObjectMask': {'column': $1, 'column_from': $2}}]; yaml.safe_dump(c, open('$D/config.yml', 'w'))"
  (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial $D --checkpoint 200000 --episodes 30 --summary \
    --env-kwargs "domain_kwargs={lift: 0.1}" | tail -n 1); done
# The lift arm again with the column from 8.5 cm (the carry's 7 cm over the block below stays out)
lift_fork "column: 0.12, column_from: 0.085" column85_120
# (stopped at 325k of the fork, 625k in all; its saves kept, replaced by its 1M saves in session 19: git checkout 4351d24 -- docs/results/agents)
$PY benchmarks/keep_agents.py --seeds 0 1 2 \
    --trial "runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+subgoal_her+object_focus+settle_placements+lift10+column85_120+forked_200k/kappa0/seed{seed}" \
    --out 'docs/results/agents/FetchStackMix2-v0_relational_lift_column/seed{seed}'
# The kept 625k two-block agents zero-shot on three blocks (never trained on three), with the zoo's mixture planning
# (lift, settling, column), 30 episodes per seed (docs/results/zero_shot/)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py \
  --trial ../docs/results/agents/FetchStackMix2-v0_relational_lift_column/seed$s --checkpoint final \
  --task sb3_plan/FetchStackMix-v0 --carry fetch_blocks --episodes 30 --summary --progress-skipping lift_from_ \
  --env-kwargs "counts=[3]" > ../docs/results/zero_shot/FetchStack3_from_FetchStackMix2-v0_lift_column_seed${s}_625k.txt); done

# Session 19. The lift fork (the lift_fork line above, rerun: the trial resumed from its 325k save with its replay buffer)
# to its 700k, 1M in all; its final saves kept in place of the 625k ones (those: git checkout 4351d24 -- docs/results/agents)
lift_fork "column: 0.12, column_from: 0.085" column85_120
F2=runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+subgoal_her+object_focus+settle_placements+lift10+column85_120+forked_200k/kappa0
$PY benchmarks/keep_agents.py --seeds 0 1 2 --trial "$F2/seed{seed}" \
    --out 'docs/results/agents/FetchStackMix2-v0_relational_lift_column_1M/seed{seed}'
# The 1M agents zero-shot on three blocks (30 episodes per seed) and four (20), never trained on either, with the zoo's
# mixture planning (lift, settling, column); and where their two-block failures end (40 episodes per seed)
for s in 0 1 2; do for n in 3 4; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F2/seed$s \
  --checkpoint final --task sb3_plan/FetchStackMix-v0 --carry fetch_blocks --episodes $((n == 3 ? 30 : 20)) --summary \
  --progress-skipping lift_from_ --env-kwargs "counts=[$n]" \
  > ../docs/results/zero_shot/FetchStack${n}_from_FetchStackMix2-v0_lift_column_seed${s}_1M.txt); done
  (cd benchmarks && OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$F2/seed$s --checkpoint final --episodes 40 \
    > ../docs/results/stuck/stall_FetchStackMix2-v0_lift_column_seed${s}_1M.md); done
# ... and seed 0's at 500k of the trial (800k in all), before its evaluations fell
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$F2/seed0 --checkpoint 500000 --episodes 40 \
  > ../docs/results/stuck/stall_FetchStackMix2-v0_lift_column_seed0_800k.md)
# ... and seed 0's 1M agent on 5 episodes, its slots, subgoal and action every 3 steps
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F2/seed0 --checkpoint final --episodes 5 --positions 3 \
  > ../docs/results/stuck/FetchStackMix2-v0_lift_column_seed0_1M_trace.txt)
# ... and its episode 4 as the planner saw it: abstract state, action, G_sub, subgoal and slots at a few steps
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY - > ../docs/results/stuck/FetchStackMix2-v0_lift_column_seed0_1M_episode4_atoms.txt <<PYEOF
import sys; sys.path.insert(0, "."); from pathlib import Path; import gymnasium as gym
gym.register_envs(__import__("gymnasium_robotics"))
from trace_episode import load_trial_agent, active_planner
task, kw, model, venv = load_trial_agent(Path("../$F2/seed0"), "final", "ddpg")
venv.seed(4); obs = venv.reset(); t = 0; done = [False]
while not done[0]:
    obs, r, done, info = venv.step(model.predict(obs, deterministic=True)[0]); p = active_planner(venv)
    if t in (18, 20, 23, 24, 40, 96):
        print(t, "S:", sorted(p.abstract_state), "| action:", p.plan.action, "| G_sub:", sorted(p.plan.sub_state),
              "| subgoal:", p.plan.subgoal.round(3).tolist(), "| achieved:", venv.get_original_obs()["achieved_goal"][0].round(3).tolist())
    t += 1
PYEOF
)

# Session 20. The lift lets the block it leaves come to rest ((rests oX), domains/blocks). First at inference, on the
# 1M agents: 100 two-block episodes per seed with the evaluation's planning (the same loop at commit b612d7a, before the
# change, wrote ..._100_episodes_lift_before_rests.txt); the stall probes again; seed 0's first 5 episodes with the
# planner's S, action and G_sub
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F2/seed$s --checkpoint final \
  --episodes 100 --summary --progress-skipping lift_from_ \
  > ../docs/results/stuck/FetchStackMix2-v0_lift_column_seed${s}_1M_100_episodes_lift_rests.txt)
  (cd benchmarks && OMP_NUM_THREADS=1 ../$PY stall_probe.py --trial ../$F2/seed$s --checkpoint final --episodes 40 \
    > ../docs/results/stuck/stall_FetchStackMix2-v0_lift_column_seed${s}_1M_rests.md); done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F2/seed0 --checkpoint final --episodes 5 --atoms \
  --positions 4 > ../docs/results/stuck/FetchStackMix2-v0_lift_column_seed0_1M_rests_trace.txt)
# The two-block agents at 800k in all (the trial's step 500k, before their evaluations fell) kept, and zero-shot on three
# blocks (30 episodes per seed)
$PY benchmarks/keep_agents.py --seeds 0 1 2 --step 500000 --trial "$F2/seed{seed}" \
    --out 'docs/results/agents/FetchStackMix2-v0_relational_lift_column_800k/seed{seed}'
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py \
  --trial ../docs/results/agents/FetchStackMix2-v0_relational_lift_column_800k/seed$s --checkpoint final \
  --task sb3_plan/FetchStackMix-v0 --carry fetch_blocks --episodes 30 --summary --progress-skipping lift_from_ \
  --env-kwargs "counts=[3]" > ../docs/results/zero_shot/FetchStack3_from_FetchStackMix2-v0_lift_column_seed${s}_800k_rests.txt); done
# The three-block stage from them, the zoo's mixture entry as it then was (lift with rests, settling, column)
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix-v0 --variants entities --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 \
    --init-from 'docs/results/agents/FetchStackMix2-v0_relational_lift_column_800k/seed{seed}' --entities fetch_blocks \
    --eval-env-kwargs "counts=[3]" settle_steps=2 settle_actions=move_o "domain_kwargs={lift: 0.1}" \
    --tag lift_column_rests+from_stack2_800k
# (stopped at 40k, 0-15 % at its evaluations, for the hover arm below; not a result)
# How the lift arm's carries meet the block below, at its saves from 500k to 1M in all (40 episodes each)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY carry_probe.py --trial ../$F2/seed$s --episodes 40 \
  --checkpoints 200000 300000 400000 450000 500000 550000 600000 650000 final \
  > ../docs/results/stuck/carry_FetchStackMix2-v0_lift_column_seed$s.md); done
# The scripted controllers with the hover (and without it), 30 episodes each
for e in sb3_plan/FetchStack2-v0 sb3_plan/FetchStack3-v0; do for k in "lift=0.1" "lift=0.1 hover=0.12"; do
  $PY benchmarks/oracle.py --env $e --episodes 30 --settle-steps 2 --settle-actions move_o --domain-kwargs $k; done; done
# The 1M agents with the hover at evaluation: 100 two-block episodes per seed, and the last five saves, 20 each
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F2/seed$s --checkpoint final \
  --episodes 100 --summary --progress-skipping lift_from_ --env-kwargs "domain_kwargs={lift: 0.1, hover: 0.12}" \
  > ../docs/results/stuck/FetchStackMix2-v0_lift_column_seed${s}_1M_100_episodes_hover_at_inference.txt); done
O=docs/results/stuck/FetchStackMix2-v0_lift_column_last5_hover_at_inference.txt; : > $O
for s in 0 1 2; do for c in 600000 625000 650000 675000 700000; do echo "seed $s checkpoint $c" >> $O
  (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$F2/seed$s --checkpoint $c --episodes 20 --summary \
    --env-kwargs "domain_kwargs={lift: 0.1, hover: 0.12}") >> $O; done; done
# The 800k and 1M agents zero-shot on three (30 episodes) and four blocks (20) with the hover; the 800k ones on 100
# three-block episodes; seed 1's 800k agent on 3 of them, traced
SKIP="lift_from_|move_o\d+_over_"
for ag in 800k 1M; do for s in 0 1 2; do for n in 3 4; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py \
  --trial ../docs/results/agents/FetchStackMix2-v0_relational_lift_column_$ag/seed$s --checkpoint final \
  --task sb3_plan/FetchStackMix-v0 --carry fetch_blocks --episodes $((n == 3 ? 30 : 20)) --summary --progress-skipping "$SKIP" \
  --env-kwargs "counts=[$n]" "domain_kwargs={lift: 0.1, hover: 0.12}" \
  > ../docs/results/zero_shot/FetchStack${n}_from_FetchStackMix2-v0_lift_column_seed${s}_${ag}_hover.txt); done; done; done
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py \
  --trial ../docs/results/agents/FetchStackMix2-v0_relational_lift_column_800k/seed$s --checkpoint final \
  --task sb3_plan/FetchStackMix-v0 --carry fetch_blocks --episodes 100 --summary --progress-skipping "$SKIP" \
  --env-kwargs "counts=[3]" "domain_kwargs={lift: 0.1, hover: 0.12}" \
  > ../docs/results/zero_shot/FetchStack3_from_FetchStackMix2-v0_lift_column_seed${s}_800k_hover_100_episodes.txt); done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../docs/results/agents/FetchStackMix2-v0_relational_lift_column_800k/seed1 \
  --checkpoint final --task sb3_plan/FetchStackMix-v0 --carry fetch_blocks --episodes 3 --atoms --positions 5 \
  --env-kwargs "counts=[3]" "domain_kwargs={lift: 0.1, hover: 0.12}" \
  > ../docs/results/stuck/FetchStack3_from_FetchStackMix2-v0_lift_column_seed1_800k_hover_trace.txt)
# The hover in training: the lift arm with hover 0.12, forked at the same 500k saves (with their buffers); budget 1M in all
lift_fork "column: 0.12, column_from: 0.085" column85_120+hover12 "lift: 0.1, hover: 0.12"
# (stopped at its 450k, 750k in all; it resumes from there) and seed 0's carries with the hover, at 600k and 750k in all
H=runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+subgoal_her+object_focus+settle_placements+lift10+column85_120+hover12+forked_200k/kappa0
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY carry_probe.py --trial ../$H/seed0 --checkpoints 300000 450000 --episodes 40 \
  > ../docs/results/stuck/carry_FetchStackMix2-v0_lift_column_hover_seed0.md)

# Session 21. The hover arm resumed from its 750k saves (with their buffers) to its 1M budget: the lift_fork line above, rerun
lift_fork "column: 0.12, column_from: 0.085" column85_120+hover12 "lift: 0.1, hover: 0.12"
# Its 1M agents kept; zero-shot on three blocks (100 episodes per seed) and four (20); every seed's carries at 800k, 900k, 1M
K=docs/results/agents/FetchStackMix2-v0_relational_lift_column_hover_1M
$PY benchmarks/keep_agents.py --seeds 0 1 2 --trial "$H/seed{seed}" --out "$K/seed{seed}"
for s in 0 1 2; do for n in 3 4; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$K/seed$s \
  --checkpoint final --task sb3_plan/FetchStackMix-v0 --carry fetch_blocks --episodes $((n == 3 ? 100 : 20)) --summary \
  --progress-skipping "$SKIP" --env-kwargs "counts=[$n]" "domain_kwargs={lift: 0.1, hover: 0.12}" \
  > ../docs/results/zero_shot/FetchStack${n}_from_FetchStackMix2-v0_lift_column_hover_seed${s}_1M$([ $n = 3 ] && echo _100_episodes).txt); done
  (cd benchmarks && OMP_NUM_THREADS=1 ../$PY carry_probe.py --trial ../$H/seed$s --checkpoints 500000 600000 final \
    --episodes 40 > ../docs/results/stuck/carry_FetchStackMix2-v0_lift_column_hover_seed${s}_800k_1M.md); done
# Seed 0's agent on 2 three-block episodes, traced
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$K/seed0 --checkpoint final --task sb3_plan/FetchStackMix-v0 \
  --carry fetch_blocks --episodes 2 --atoms --positions 5 --env-kwargs "counts=[3]" "domain_kwargs={lift: 0.1, hover: 0.12}" \
  > ../docs/results/stuck/FetchStack3_from_FetchStackMix2-v0_lift_column_hover_seed0_1M_trace.txt)
# The three-block stage from them: one to three blocks (the zoo's mixture entry, hover included), evaluated on three
$G --num-cpus 3 --tasks sb3_plan/FetchStackMix-v0 --variants entities --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 \
    --init-from "$K/seed{seed}" --entities fetch_blocks \
    --eval-env-kwargs "counts=[3]" settle_steps=2 settle_actions=move_o "domain_kwargs={lift: 0.1, hover: 0.12}" \
    --tag hover+from_stack2_hover_1M
# (stopped at its 100k, 1.1M in all; it resumes from its 100k checkpoints with their buffers) and 30 three-block
# episodes per seed at that save
T=runs/grid/sb3_plan_FetchStackMix-v0/ddpg-entities+hover+from_stack2_hover_1M/kappa0
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$T/seed$s --checkpoint 100000 \
  --episodes 30 --summary --progress-skipping "$SKIP" --env-kwargs "counts=[3]" \
  > ../docs/results/stuck/FetchStack3_stage_hover_seed${s}_100k_30_episodes.txt); done
# The stage's line again, stopped at its 125k (1.125M in all)

# --- Session 22 (2026-12-17): FetchToolUse with the object-centric agent ---
# FetchToolUse from scratch with the relational extractor (its fetch_tool_use spec: robot, rake, block tokens) and the
# mixtures' learner: the HER authors' action_l2, SubgoalHerReplayBuffer, discounted (and clamped) as a 50-step task
XT="features_extractor_class=__import__('sb3_plan.extractors', fromlist=['x']).EntityExtractor, features_extractor_kwargs=dict(entities='fetch_tool_use', token_layers=(256,), embed_dim=128, robot_context=True)"
$G --num-cpus 3 --tasks sb3_plan/FetchToolUse-v0 --variants entities --seeds 0 1 2 --steps 500000 --checkpoint-freq 25000 \
    --eval-freq 10000 --eval-episodes 20 \
    --hyperparams "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $XT)" gamma=0.98 \
      "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
    --tag relational+l2+subgoal_her+gamma98
# (stopped at 77k: no subgoal reached) and what its agents do at the first subgoal and at relabelled goals; which
# relabelled goal values VecNormalize clips on each task under random actions
A=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98/kappa0
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY goal_probe.py --trial ../$A/seed$s --checkpoint 60000 --episodes 2 \
  > ../docs/results/goal_statistics/FetchToolUse_own_statistics_seed${s}_60k.txt); done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY goal_statistics.py --episodes 10 > ../docs/results/goal_statistics/random_actions.md)
# the same read from saved statistics: a kept FetchStack1 and two-block agent, the FetchToolUse runs' 60k saves
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY goal_statistics.py --saved ../docs/results/agents/FetchStack1-v0_relational_settle_placements/seed0/checkpoints/*vecnormalize* \
  ../docs/results/agents/FetchStackMix2-v0_relational_lift_column_hover_1M/seed0/checkpoints/*vecnormalize* \
  ../$A/seed0/checkpoints/rl_model_vecnormalize_60000_steps.pkl \
  ../runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals/kappa0/seed0/checkpoints/rl_model_vecnormalize_60000_steps.pkl \
  > ../docs/results/goal_statistics/saved.md)
# The same with one normaliser for the achieved and the desired goals (sb3_plan.goal_normalization)
$G --num-cpus 3 --tasks sb3_plan/FetchToolUse-v0 --variants entities --seeds 0 1 2 --steps 500000 --checkpoint-freq 25000 \
    --eval-freq 10000 --eval-episodes 20 \
    --hyperparams "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $XT)" gamma=0.98 \
      "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
      "callback=[sb3_plan.goal_normalization.SharedGoalStatistics]" \
    --tag relational+l2+subgoal_her+gamma98+shared_goals
# (stopped at 60k: no subgoal reached) and its agents probed as the first run's
B=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals/kappa0
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY goal_probe.py --trial ../$B/seed$s --checkpoint 60000 --episodes 2 \
  > ../docs/results/goal_statistics/FetchToolUse_shared_statistics_seed${s}_60k.txt); done
# The same with half the training episodes started part of the way to the rake (evaluated from the usual start; the
# env's start_toward_rake_prob was removed in session 23, ScriptedStartWrapper's starts doing its job: run it at 81a3a21)
$G --num-cpus 3 --tasks sb3_plan/FetchToolUse-v0 --variants entities --seeds 0 1 2 --steps 500000 --checkpoint-freq 25000 \
    --eval-freq 10000 --eval-episodes 20 --env-kwargs start_toward_rake_prob=0.5 --eval-env-kwargs start_toward_rake_prob=0 \
    --hyperparams "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $XT)" gamma=0.98 \
      "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
      "callback=[sb3_plan.goal_normalization.SharedGoalStatistics]" \
    --tag relational+l2+subgoal_her+gamma98+shared_goals+toward_rake50
# (stopped at 120k: it reaches the rake, no further) and its 120k saves from the usual start: 20 episodes, and one traced
C=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+toward_rake50/kappa0
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$C/seed$s --checkpoint 120000 --episodes 20 \
  --summary --env-kwargs start_toward_rake_prob=0 > ../docs/results/stuck/FetchToolUse_toward_rake50_seed${s}_120k_20_episodes.txt); done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$C/seed1 --checkpoint 120000 --episodes 1 --positions 5 \
  --env-kwargs start_toward_rake_prob=0 > ../docs/results/stuck/FetchToolUse_toward_rake50_seed1_120k_trace.txt)
# FetchStack1 (the zoo's MLP entry) on its own targets (on the table, 10 cm or more from the block) instead of the zoo's
# lifted ones, with the goal statistics shared, and beside it without (both stopped at the session's end)
$G --num-cpus 3 --tasks sb3_plan/FetchStack1-v0 --variants planned --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 \
    --env-kwargs air_target_prob=0 target_min_distance=0.1 \
    --hyperparams "callback=[sb3_plan.goal_normalization.SharedGoalStatistics]" --tag own_targets+shared_goals &
$G --num-cpus 3 --tasks sb3_plan/FetchStack1-v0 --variants planned --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 \
    --env-kwargs air_target_prob=0 target_min_distance=0.1 --tag own_targets
wait
# Next: the three-block stage's line above again (to its 300k)

# --- Session 23 (2026-12-17): FetchToolUse started along the scripted controller's run ---
# The shared-statistics run of session 22 with half the training episodes started after 1-60 steps of the scripted rake
# controller (sb3_plan.controllers.fetch_rake: grasp point at about step 11, rake behind the block at 36, success at 72),
# through ScriptedStartWrapper and ScriptedStartsInTraining (evaluated from the usual start)
$G --num-cpus 3 --tasks sb3_plan/FetchToolUse-v0 --variants entities --seeds 0 1 2 --steps 500000 --checkpoint-freq 25000 \
    --eval-freq 10000 --eval-episodes 20 \
    --hyperparams "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $XT)" gamma=0.98 \
      "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
      "env_wrapper=[{sb3_plan.wrappers.ObservationNoiseWrapper: {kappa: 0.0}}, sb3_plan.wrappers.PlannerSubgoalWrapper, {sb3_plan.wrappers.ScriptedStartWrapper: {controller: fetch_rake, max_steps: 60}}]" \
      "callback=[sb3_plan.goal_normalization.SharedGoalStatistics, {sb3_plan.callbacks.ScriptedStartsInTraining: {prob: 0.5}}]" \
    --tag relational+l2+subgoal_her+gamma98+shared_goals+scripted50
# (stopped at 210k: the grasp point, no further) and its saves from the usual start and from scripted starts (20 episodes
# each), one traced, and what its critics make of the fingers where the plan moves the rake
S=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50/kappa0
SC="{sb3_plan.wrappers.ScriptedStartWrapper: {controller: fetch_rake, max_steps: 60, prob: 1.0}}"
O=../docs/results/scripted_starts
for k in 20 40 60 100 120 140 200; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$S/seed$s \
  --checkpoint ${k}000 --episodes 20 --summary > $O/FetchToolUse_seed${s}_${k}k_20_episodes.txt); done; done
for k in 60 100 140 200; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$S/seed$s \
  --checkpoint ${k}000 --episodes 20 --summary --add-wrapper "$SC" > $O/FetchToolUse_seed${s}_${k}k_from_scripted_starts.txt); done; done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$S/seed2 --checkpoint 140000 --episodes 3 --positions 1 --atoms \
  --add-wrapper "$SC" > $O/FetchToolUse_seed2_140k_trace_from_scripted_starts.txt)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$S/seed$s --checkpoint 140000 --episodes 5 \
  > $O/FetchToolUse_rake_probe_seed${s}_140k.txt; OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$S/seed$s --checkpoint 140000 \
  --episodes 10 --scripted-starts 60 > $O/FetchToolUse_rake_probe_seed${s}_140k_scripted_starts.txt); done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --buffer ../$S/seed*/checkpoints/rl_model_replay_buffer_200000_steps.pkl \
  > $O/FetchToolUse_replay_200k.txt)
# FetchPickAndPlace (the zoo's entry) with the goal statistics shared, and beside it as it is, six trials at a time
$G --num-cpus 3 --tasks FetchPickAndPlace-v4 --variants planned --seeds 0 1 2 --steps 200000 --checkpoint-freq 25000 \
    --eval-freq 5000 --eval-episodes 20 \
    --hyperparams "callback=[sb3_plan.goal_normalization.SharedGoalStatistics]" --tag shared_goals &
$G --num-cpus 3 --tasks FetchPickAndPlace-v4 --variants planned --seeds 0 1 2 --steps 200000 --checkpoint-freq 25000 \
    --eval-freq 5000 --eval-episodes 20 --tag session23
wait

# --- Session 24 (2026-12-18): FetchToolUse with the fingers in the goal ---
# Session 23's scripted-start run with the tool-use domain's grasp step (tool_use.domain(grasp=True): a fingers slot,
# (fingers_open), (holding rake), grasp_rake) and the entity spec that gives the robot's token the fingers slot
XG="features_extractor_class=__import__('sb3_plan.extractors', fromlist=['x']).EntityExtractor, features_extractor_kwargs=dict(entities='fetch_tool_use_grasp', token_layers=(256,), embed_dim=128, robot_context=True)"
grasp_run() {  # the run with its tag's last part ($1), wrappers before the task's ($2, with a trailing ", "), more
  # of the domain's arguments ($3, with a leading ", ") and more of ScriptedStartsInTraining's ($4, the same)
  $G --num-cpus 3 --tasks sb3_plan/FetchToolUse-v0 --variants entities --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 \
    --eval-freq 10000 --eval-episodes 20 \
    --hyperparams "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $XG)" gamma=0.98 \
      "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
      "env_wrapper=[$2{sb3_plan.wrappers.ObservationNoiseWrapper: {kappa: 0.0}}, {sb3_plan.wrappers.PlannerSubgoalWrapper: {domain_kwargs: {grasp: true$3}}}, {sb3_plan.wrappers.ScriptedStartWrapper: {controller: fetch_rake, max_steps: 60}}]" \
      "callback=[sb3_plan.goal_normalization.SharedGoalStatistics, {sb3_plan.callbacks.ScriptedStartsInTraining: {prob: 0.5$4}}]" \
    --tag "relational+l2+subgoal_her+gamma98+shared_goals+scripted50+$1"
}
grasp_run grasp
# (stopped at 100k: its fingers slot was the two finger joints, which shift apart as the gripper slides across the
# handle; run it at 9be8f73) and its saves from the usual start, 20 episodes, and steps from the first grasp on (run at
# 9be8f73 too, rake_probe.py --steps from this commit)
R=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+grasp/kappa0
for k in 40 100; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$R/seed$s \
  --checkpoint ${k}000 --episodes 20 --summary > ../docs/results/grasp/FetchToolUse_joints_seed${s}_${k}k_20_episodes.txt); done; done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$R/seed0 --checkpoint 80000 --episodes 1 --steps \
  > ../docs/results/grasp/FetchToolUse_joints_seed0_80k_steps.txt)
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$R/seed0 --checkpoint 100000 --episodes 2 --steps \
  > ../docs/results/grasp/FetchToolUse_joints_seed0_100k_steps.txt)
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --buffer ../$R/seed*/checkpoints/rl_model_replay_buffer_100000_steps.pkl \
  > ../docs/results/grasp/FetchToolUse_joints_replay_100k.txt)
# The same with the fingers slot the fingers' opening (the joints' sum, FetchToolUse's last observation value)
grasp_run opening
# (stopped at 200k) and its saves from the usual start and from scripted starts (20 episodes each), the steps from the
# first grasp on, and its 200k buffers
P=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+opening/kappa0
O=../docs/results/grasp
for k in 40 100 200; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$P/seed$s \
  --checkpoint ${k}000 --episodes 20 --summary > $O/FetchToolUse_opening_seed${s}_${k}k_20_episodes.txt); done; done
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$P/seed$s --checkpoint 200000 \
  --episodes 20 --summary --add-wrapper "$SC" > $O/FetchToolUse_opening_seed${s}_200k_from_scripted_starts.txt; \
  OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$P/seed$s --checkpoint 200000 --episodes 2 --steps \
  > $O/FetchToolUse_opening_seed${s}_200k_steps.txt); done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$P/seed1 --checkpoint 80000 --episodes 1 --steps \
  > $O/FetchToolUse_opening_seed1_80k_steps.txt)
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --buffer ../$P/seed*/checkpoints/rl_model_replay_buffer_200000_steps.pkl \
  > $O/FetchToolUse_opening_replay_200k.txt)

# --- Session 25: FetchToolUse, the gripper's position between the fingers; a finger switch ---
# The grasp-step run of session 24 with FetchToolUse's achieved gripper position the point between the fingers
# (sb3_plan/envs/fetch_tool_use.py from 5d7b159 on; stopped at 120k)
grasp_run between_fingers
# its saves from the usual start (20 episodes), why its plans fell back from a rake step (20 episodes, without and with
# DDPG's exploration noise), and its 120k buffers; the same fallback counts for session 24's opening run
B=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers/kappa0
for k in 40 100 120; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$B/seed$s \
  --checkpoint ${k}000 --episodes 20 --summary > $O/FetchToolUse_between_seed${s}_${k}k_20_episodes.txt); done; done
losses() {  # trial folder, checkpoint, output file
  (cd benchmarks && for n in 0 0.2; do OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$1 --checkpoint $2 --episodes 20 \
    --losses --noise $n; done > $3)
}
for s in 0 1 2; do losses $B/seed$s 120000 $O/FetchToolUse_between_seed${s}_120k_losses.txt; done
for k in 100 200; do for s in 0 1 2; do losses $P/seed$s ${k}000 $O/FetchToolUse_opening_seed${s}_${k}k_losses.txt; done; done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --buffer ../$B/seed*/checkpoints/rl_model_replay_buffer_120000_steps.pkl \
  > $O/FetchToolUse_between_replay_120k.txt)
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --buffer ../$P/seed*/checkpoints/rl_model_replay_buffer_200000_steps.pkl \
  > $O/FetchToolUse_opening_replay_200k.txt)
# The same with GripperLatchWrapper first: the fingers' command a switch (closed below -0.5, open above +0.5)
grasp_run between_fingers+latch "sb3_plan.wrappers.GripperLatchWrapper, "
# (stopped at 180k) and its saves from the usual start and from scripted starts, its fallbacks, steps and 180k buffers
L=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch/kappa0
for k in 40 100 180; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$L/seed$s \
  --checkpoint ${k}000 --episodes 20 --summary > $O/FetchToolUse_latch_seed${s}_${k}k_20_episodes.txt); done; done
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$L/seed$s --checkpoint 180000 \
  --episodes 20 --summary --add-wrapper "$SC" > $O/FetchToolUse_latch_seed${s}_180k_from_scripted_starts.txt; \
  OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$L/seed$s --checkpoint 180000 --episodes 2 --steps \
  > $O/FetchToolUse_latch_seed${s}_180k_steps.txt); losses $L/seed$s 180000 $O/FetchToolUse_latch_seed${s}_180k_losses.txt; done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --buffer ../$L/seed*/checkpoints/rl_model_replay_buffer_180000_steps.pkl \
  > $O/FetchToolUse_latch_replay_180k.txt)
# The opening under each finger command after the scripted grasp (no agent)
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --commands > $O/FetchToolUse_finger_commands.txt)

# --- Session 26: FetchToolUse, a hold band that admits the grip's squeeze ---
# The scripted controller with the fingers slot's tolerance 0.01 (0.021-0.041 holds) beside the default 0.005
for t in 0.005 0.01; do (cd benchmarks && ../$PY oracle.py --env sb3_plan/FetchToolUse-v0 --episodes 25 --domain-kwargs grasp=True \
  "thresholds={\"fingers\": $t}" > $O/oracle_FetchToolUse_fingers_threshold_$t.json); done
# The finger-switch run with that tolerance
grasp_run between_fingers+latch+hold10 "sb3_plan.wrappers.GripperLatchWrapper, " ", thresholds: {fingers: 0.01}"
# (stopped at 120k) its saves from the usual start (20 episodes) and its fallbacks at 40k, 100k and 120k, its steps at
# 40k and 120k, its 120k saves from scripted starts and its 120k buffers
H=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10/kappa0
for k in 40 100 120; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$H/seed$s \
  --checkpoint ${k}000 --episodes 20 --summary > $O/FetchToolUse_hold10_seed${s}_${k}k_20_episodes.txt); \
  losses $H/seed$s ${k}000 $O/FetchToolUse_hold10_seed${s}_${k}k_losses.txt; done; done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$H/seed0 --checkpoint 40000 --episodes 1 --steps \
  > $O/FetchToolUse_hold10_seed0_40k_steps.txt)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$H/seed$s --checkpoint 120000 \
  --episodes 20 --summary --add-wrapper "$SC" > $O/FetchToolUse_hold10_seed${s}_120k_from_scripted_starts.txt; \
  OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$H/seed$s --checkpoint 120000 --episodes 2 --steps \
  > $O/FetchToolUse_hold10_seed${s}_120k_steps.txt); done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --buffer ../$H/seed*/checkpoints/rl_model_replay_buffer_120000_steps.pkl \
  > $O/FetchToolUse_hold10_replay_120k.txt)
# Drags held after the scripted grasp, with and without the arm pressing down (no agent)
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --press > $O/FetchToolUse_pressed_drags.txt)
# How its actors' arm commands follow their subgoal's slots at 120k (5 episodes from the usual start, 10 from scripted ones)
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$H/seed$s --checkpoint 120000 --episodes 5 \
  --goal-sensitivity > $O/FetchToolUse_hold10_seed${s}_120k_goal_sensitivity.txt; \
  OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$H/seed$s --checkpoint 120000 --episodes 10 --scripted-starts 60 \
  --goal-sensitivity > $O/FetchToolUse_hold10_seed${s}_120k_goal_sensitivity_scripted_starts.txt); done
# The hold-band run with the scripted steps of each start in the replay buffer as well (ScriptedStartsInTraining's replay)
grasp_run between_fingers+latch+hold10+replay "sb3_plan.wrappers.GripperLatchWrapper, " ", thresholds: {fingers: 0.01}" \
  ", replay: true"
# (stopped at 170k) its saves from the usual start (20 episodes) and its fallbacks at 40k, 80k, 100k and 160k, its 160k
# saves from scripted starts, steps and buffers, and how its actors follow their subgoal at 120k and 160k
R=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+replay/kappa0
for k in 40 80 100 160; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$R/seed$s \
  --checkpoint ${k}000 --episodes 20 --summary > $O/FetchToolUse_replay_seed${s}_${k}k_20_episodes.txt); \
  losses $R/seed$s ${k}000 $O/FetchToolUse_replay_seed${s}_${k}k_losses.txt; done; done
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$R/seed$s --checkpoint 160000 \
  --episodes 20 --summary --add-wrapper "$SC" > $O/FetchToolUse_replay_seed${s}_160k_from_scripted_starts.txt; \
  OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$R/seed$s --checkpoint 160000 --episodes 2 --steps \
  > $O/FetchToolUse_replay_seed${s}_160k_steps.txt); \
  for k in 120 160; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$R/seed$s --checkpoint ${k}000 \
  --episodes 10 --scripted-starts 60 --goal-sensitivity > $O/FetchToolUse_replay_seed${s}_${k}k_goal_sensitivity_scripted_starts.txt); \
  done; done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --buffer ../$R/seed*/checkpoints/rl_model_replay_buffer_160000_steps.pkl \
  > $O/FetchToolUse_replay_buffer_160k.txt)
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$R/seed1 --checkpoint 40000 --episodes 1 --steps \
  > $O/FetchToolUse_replay_seed1_40k_steps.txt; OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$R/seed0 --checkpoint 80000 \
  --episodes 1 --steps > $O/FetchToolUse_replay_seed0_80k_steps.txt)

# --- Session 27: FetchToolUse, the held rake by way of a point past the block (tool_use.domain(detour=0.2)) ---
# Straight drags from the rake's start on 300 starts: to the point behind the block, and along the detour's two legs
(cd benchmarks && ../$PY rake_probe.py --sweeps 300 > $O/FetchToolUse_straight_sweeps_300.txt)
# The scripted controller through the detour's subgoals
(cd benchmarks && ../$PY oracle.py --env sb3_plan/FetchToolUse-v0 --episodes 25 --domain-kwargs grasp=True \
  'thresholds={"fingers": 0.01}' detour=0.2 > $O/oracle_FetchToolUse_detour_0.2.json)
# The hold-band run with the detour
grasp_run between_fingers+latch+hold10+detour "sb3_plan.wrappers.GripperLatchWrapper, " ", thresholds: {fingers: 0.01}, detour: 0.2"
# its saves from the usual start (20 episodes), its fallbacks, how its actors follow their subgoal and what its critics
# rank (10 episodes from scripted starts each); at the last save also from scripted starts, its steps and its buffers
D=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour/kappa0
arm_probe() {  # the arm's folder, its name in the output files, its algorithm, the save (thousands), "final" for more
  for s in 0 1 2; do (cd benchmarks && T="../$1/seed$s --algo $3" && C=--checkpoint=${4}000 && P=$O/FetchToolUse_${2}_seed${s}_${4}k
    OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial $T $C --episodes 20 --summary > ${P}_20_episodes.txt
    for n in 0 0.2; do OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial $T $C --episodes 20 --losses --noise $n; done > ${P}_losses.txt
    OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial $T $C --episodes 10 --scripted-starts 60 --goal-sensitivity \
      > ${P}_goal_sensitivity_scripted_starts.txt
    OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial $T $C --episodes 10 --scripted-starts 60 > ${P}_critic_scripted_starts.txt
    if [ "${5:-}" = final ]; then
      OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial $T $C --episodes 20 --summary --add-wrapper "$SC" > ${P}_from_scripted_starts.txt
      OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial $T $C --episodes 2 --steps > ${P}_steps.txt
    fi); done
  if [ "${5:-}" = final ]; then (cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py \
    --buffer ../$1/seed*/checkpoints/rl_model_replay_buffer_${4}000_steps.pkl > $O/FetchToolUse_${2}_buffer_${4}k.txt); fi
}
for k in 40 80 120; do arm_probe $D detour ddpg $k; done
arm_probe $D detour ddpg 140 final
# The same arm with SAC (the zoo's sac entry: no action noise, no target clamp, no actor penalty; the extractor and
# everything else as above), stopped at the session's end; its saves probed as the DDPG arm's
$G --num-cpus 3 --algo sac --tasks sb3_plan/FetchToolUse-v0 --variants entities --seeds 0 1 2 --steps 300000 \
  --checkpoint-freq 25000 --eval-freq 10000 --eval-episodes 20 \
  --hyperparams "policy_kwargs=dict(net_arch=[256, 256], $XG)" gamma=0.98 \
    "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
    "env_wrapper=[sb3_plan.wrappers.GripperLatchWrapper, {sb3_plan.wrappers.ObservationNoiseWrapper: {kappa: 0.0}}, {sb3_plan.wrappers.PlannerSubgoalWrapper: {domain_kwargs: {grasp: true, thresholds: {fingers: 0.01}, detour: 0.2}}}, {sb3_plan.wrappers.ScriptedStartWrapper: {controller: fetch_rake, max_steps: 60}}]" \
    "callback=[sb3_plan.goal_normalization.SharedGoalStatistics, {sb3_plan.callbacks.ScriptedStartsInTraining: {prob: 0.5}}]" \
  --tag "relational+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour"
DS=runs/grid/sb3_plan_FetchToolUse-v0/sac-entities+relational+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour/kappa0
arm_probe $DS sac_detour sac 40
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$DS/seed$s --algo sac \
  --checkpoint 60000 --episodes 20 --summary > $O/FetchToolUse_sac_detour_seed${s}_60k_20_episodes.txt); done
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$DS/seed0 --algo sac --checkpoint 60000 --episodes 1 --steps \
  > $O/FetchToolUse_sac_detour_seed0_60k_steps.txt)

# --- Session 28: FetchToolUse, the pull in legs of at most 15 cm (tool_use.domain(pull_step=0.15)) ---
# The scripted controller through the legs' subgoals
(cd benchmarks && ../$PY oracle.py --env sb3_plan/FetchToolUse-v0 --episodes 25 --domain-kwargs grasp=True \
  'thresholds={"fingers": 0.01}' detour=0.2 pull_step=0.15 > $O/oracle_FetchToolUse_legs_0.15.json)
# The detour arm with the pull in legs
grasp_run between_fingers+latch+hold10+detour+legs15 "sb3_plan.wrappers.GripperLatchWrapper, " \
  ", thresholds: {fingers: 0.01}, detour: 0.2, pull_step: 0.15"
# The detour arm's saves from scripted starts (20 episodes each; its 140k ones again, with the successes by where they started)
for k in 40 80 140; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$D/seed$s \
  --checkpoint ${k}000 --episodes 20 --summary --add-wrapper "$SC" > $O/FetchToolUse_detour_seed${s}_${k}k_from_scripted_starts.txt); done; done
# its saves from the usual start and from scripted starts (20 episodes each); at 80k and 180k its fallbacks from scripted
# starts, at 180k how its actors follow their subgoals; seed 0's steps, critic and goal sensitivity at 80k and 120k
L=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour+legs15/kappa0
for k in 40 80 120 180; do for s in 0 1 2; do (cd benchmarks && P=$O/FetchToolUse_legs_seed${s}_${k}k
  OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$L/seed$s --checkpoint ${k}000 --episodes 20 --summary > ${P}_20_episodes.txt
  OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$L/seed$s --checkpoint ${k}000 --episodes 20 --summary --add-wrapper "$SC" \
    > ${P}_from_scripted_starts.txt); done; done
for k in 80 180; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$L/seed$s \
  --checkpoint ${k}000 --episodes 20 --scripted-starts 60 --losses > $O/FetchToolUse_legs_seed${s}_${k}k_losses_scripted_starts.txt); done; done
for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$L/seed$s --checkpoint 180000 --episodes 10 \
  --scripted-starts 60 --goal-sensitivity > $O/FetchToolUse_legs_seed${s}_180k_goal_sensitivity_scripted_starts.txt); done
for k in 80 120; do (cd benchmarks && T="--trial ../$L/seed0 --checkpoint ${k}000 --scripted-starts 60" && P=$O/FetchToolUse_legs_seed0_${k}k
  OMP_NUM_THREADS=1 ../$PY rake_probe.py $T --episodes 6 --steps > ${P}_steps_scripted_starts.txt
  OMP_NUM_THREADS=1 ../$PY rake_probe.py $T --episodes 10 > ${P}_critic_scripted_starts.txt
  OMP_NUM_THREADS=1 ../$PY rake_probe.py $T --episodes 10 --goal-sensitivity > ${P}_goal_sensitivity_scripted_starts.txt); done

# --- Session 28: PointFourRooms with TQC on SAC's settings (zoo_configs/sac.py's entry, its critics TQC's truncated
# quantile critics: 2 critics of 25 quantiles, the top 2 of each dropped), 3 seeds, beside sac-planned; stopped at 40k,
# once seed 1 had failed the held test (50 % at 30k) ---
$G --num-cpus 3 --algo tqc --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps 200000 --eval-freq 10000 \
  --hyperparams "policy_kwargs=dict(net_arch=[48, 48, 48], n_critics=2)" batch_size=256 gradient_steps=210 --tag sac_settings

# --- Session 29: the averaged actor (sb3_plan.callbacks.AveragedActorCallback, horizon 10k env steps). It ran at
# fd0d136, given through --hyperparams "callback=[{sb3_plan.callbacks.AveragedActorCallback: {horizon: 10000}}]";
# the zoo's sac entry has it since, so the SAC command is the session-10 one with a tag (a second one is refused) ---
# PointFourRooms, SAC, 3 seeds, 200k, beside sac-planned (session 10)
$G --num-cpus 3 --algo sac --tasks sb3_plan/PointFourRooms-v0 --variants planned --seeds 0 1 2 --steps 200000 --eval-freq 10000 \
  --tag averaged10k
# FetchStack1 from scratch, the relational object-centric DDPG (session 11's relational+l2+pnp_targets), 3 seeds, 300k
$G --num-cpus 3 --tasks sb3_plan/FetchStack1-v0 --variants entities --seeds 0 1 2 --steps 300000 --checkpoint-freq 25000 $TK \
    --hyperparams "policy_kwargs=dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $X)" \
    "callback=[{sb3_plan.callbacks.AveragedActorCallback: {horizon: 10000}}]" --tag relational+l2+pnp_targets+averaged10k
# FetchToolUse, session 28's legs arm acting with the average (the fourth argument closes ScriptedStartsInTraining's
# entry and adds the callback after it); started in the session's last 30 min: it resumes from its saves
grasp_run between_fingers+latch+hold10+detour+legs15+averaged10k "sb3_plan.wrappers.GripperLatchWrapper, " \
  ", thresholds: {fingers: 0.01}, detour: 0.2, pull_step: 0.15" "}}, {sb3_plan.callbacks.AveragedActorCallback: {horizon: 10000"

# --- Session 30: the FetchToolUse averaged arm (session 29's command above) resumed from its 20k saves, stopped at
# its 140k ones; its saves from the usual start and from scripted starts (20 episodes each), acting with the saved
# actor (the average) and with the target actor (nearest the live one), and how its actors follow the reach's
# subgoal; the legs arm's (session 28) at the same saves; how far the actors' weights move (FetchStack1's averaged
# run of session 29 beside) ---
A=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour+legs15+averaged10k/kappa0
L=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour+legs15/kappa0
F=runs/grid/sb3_plan_FetchStack1-v0/ddpg-entities+relational+l2+pnp_targets+averaged10k/kappa0
for k in 40 80 120; do for s in 0 1 2; do (cd benchmarks && P=$O/FetchToolUse_averaged_seed${s}_${k}k
  for who in "" --target-actor; do W=${who:+_target_actor}
    OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$A/seed$s --checkpoint ${k}000 --episodes 20 --summary $who \
      > ${P}${W}_20_episodes.txt
    OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$A/seed$s --checkpoint ${k}000 --episodes 20 --summary $who \
      --add-wrapper "$SC" > ${P}${W}_from_scripted_starts.txt
    OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$A/seed$s --checkpoint ${k}000 --episodes 5 --goal-sensitivity $who \
      > ${P}${W}_goal_sensitivity.txt; done
  OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$L/seed$s --checkpoint ${k}000 --episodes 5 --goal-sensitivity \
    > $O/FetchToolUse_legs_seed${s}_${k}k_goal_sensitivity.txt); done; done
for s in 0 1 2; do (cd benchmarks && for T in averaged legs; do [ $T = averaged ] && D=$A || D=$L
  OMP_NUM_THREADS=1 ../$PY actor_drift.py --trial ../$D/seed$s --checkpoints 20000 40000 80000 120000 140000 \
    > $O/FetchToolUse_${T}_seed${s}_actor_drift.txt; done
  OMP_NUM_THREADS=1 ../$PY actor_drift.py --trial ../$F/seed$s --checkpoints 25000 50000 100000 150000 250000 \
    > ../docs/results/averaged/FetchStack1_averaged_seed${s}_actor_drift.txt); done
# The rake and block positions a start begins at, by the scripted steps before it (12 starts each)
OMP_NUM_THREADS=1 $PY benchmarks/scripted_start_progress.py --trial $A/seed0 --steps 24 30 36 42 48 54 60 66 72 78 \
  > docs/results/grasp/FetchToolUse_legs_scripted_start_progress.txt
# The pull stage: the legs arm (session 28) with every episode, training and evaluation, started after 40-75 steps of
# the scripted controller (the rake behind the block, or one or two legs on), no ScriptedStartsInTraining; 3 seeds,
# stopped at 60k (grasp_run's command but for the starts' wrapper and the callbacks; XG as set above it)
PS="{sb3_plan.wrappers.ScriptedStartWrapper: {controller: fetch_rake, min_steps: 40, max_steps: 75, prob: 1.0}}"  # its starts
pull_stage() {  # run_grid's variant, the policy's kwargs, --steps, the tag
  $G --num-cpus 3 --tasks sb3_plan/FetchToolUse-v0 --variants $1 --seeds 0 1 2 --steps $3 --checkpoint-freq 20000 \
    --eval-freq 10000 --eval-episodes 20 \
    --hyperparams "policy_kwargs=dict($2)" gamma=0.98 \
      "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
      "env_wrapper=[sb3_plan.wrappers.GripperLatchWrapper, {sb3_plan.wrappers.ObservationNoiseWrapper: {kappa: 0.0}}, {sb3_plan.wrappers.PlannerSubgoalWrapper: {domain_kwargs: {grasp: true, thresholds: {fingers: 0.01}, detour: 0.2, pull_step: 0.15}}}, $PS]" \
      "callback=[sb3_plan.goal_normalization.SharedGoalStatistics]" \
    --tag "$4"
}
pull_stage entities "net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $XG" 300000 \
  relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage
# The pull stage's starts without the agent (zero actions; the floor), and the legs arm's saves from them (20 episodes)
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$L/seed0 --checkpoint 80000 --episodes 60 --summary \
  --zero-actions --add-wrapper "$PS" > $O/FetchToolUse_pull_starts_zero_actions_60_episodes.txt)
for k in 80 180; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$L/seed$s \
  --checkpoint ${k}000 --episodes 20 --summary --add-wrapper "$PS" > $O/FetchToolUse_legs_seed${s}_${k}k_from_pull_starts.txt); done; done
# The pull stage's saves (its own starts; 20 episodes each, successes by the plan progress they started at) and how its
# holds are lost (20 episodes)
P=runs/grid/sb3_plan_FetchToolUse-v0/ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage/kappa0
for k in 20 40 60; do for s in 0 1 2; do (cd benchmarks && Q=$O/FetchToolUse_pull_stage_seed${s}_${k}k
  OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$P/seed$s --checkpoint ${k}000 --episodes 20 --summary > ${Q}_20_episodes.txt
  OMP_NUM_THREADS=1 ../$PY rake_probe.py --trial ../$P/seed$s --checkpoint ${k}000 --episodes 20 --losses > ${Q}_losses.txt); done; done

# --- Session 31: a reverse curriculum on the scripted run, forked from the pull stage's 60k saves (run_grid
# --fork-from: its model, replay buffer and step count). Each stage changes only where training episodes start;
# every stage's evaluations start from the usual start, and train_freq is in steps (7 gradient steps every 10 env
# steps, the pull stage's 0.7 per env step) so the update ratio does not change with the episodes' length ---
T=runs/grid/sb3_plan_FetchToolUse-v0
TAGP=relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage
reverse_stage() {  # its tag's last part, the trial it forks from, the save, its last step, min_steps, the start
  # prob, max_steps (75 unless given); $CB, when set, is the starts' callback instead of ScriptedStartsInTraining;
  # $GRIP, when set, the gripper slot's threshold (m) instead of the domain's 0.02; $HOLD, when set, the domain's
  # hold_radius (m); $NET, $VARIANT and $BASE, when set, the policy's kwargs, run_grid's variant and the tag's first
  # part instead of the relational agent's ($XG's), entities and $TAGP
  local cb=${CB:-"{sb3_plan.callbacks.ScriptedStartsInTraining: {prob: $6}}"}
  local net=${NET:-"net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0, $XG"}
  $G --num-cpus 3 --tasks sb3_plan/FetchToolUse-v0 --variants ${VARIANT:-entities} --seeds 0 1 2 --steps $4 \
    --checkpoint-freq 20000 --eval-freq 10000 --eval-episodes 20 --fork-from "$2/kappa0/seed{seed}" --fork-at $3 \
    --hyperparams "policy_kwargs=dict($net)" gamma=0.98 \
      "train_freq=[10, step]" gradient_steps=7 \
      "replay_buffer_class=__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer" \
      "env_wrapper=[sb3_plan.wrappers.GripperLatchWrapper, {sb3_plan.wrappers.ObservationNoiseWrapper: {kappa: 0.0}}, {sb3_plan.wrappers.PlannerSubgoalWrapper: {domain_kwargs: {grasp: true, thresholds: {fingers: 0.01${GRIP:+, gripper: $GRIP}}, detour: 0.2, pull_step: 0.15${HOLD:+, hold_radius: $HOLD}}}}, {sb3_plan.wrappers.ScriptedStartWrapper: {controller: fetch_rake, min_steps: $5, max_steps: ${7:-75}}}]" \
      "callback=[sb3_plan.goal_normalization.SharedGoalStatistics, $cb]" \
    --tag "${BASE:-$TAGP}+$1"
}
# every training episode started after 20-75 scripted steps (the pull and the grasped rake's carry), 60k to 100k
reverse_stage starts20 $T/ddpg-entities+$TAGP 60000 100000 20 1.0
# then half of them after 1-75 scripted steps and half from the usual start (the legs arm's mix), from 100k on;
# stopped at 180k (it first ran with a1ba0f0's fork fix)
reverse_stage starts20+starts1 $T/ddpg-entities+$TAGP+starts20 100000 200000 1 0.5
# their saves from the usual start, from scripted starts ($SC as set in session 23, or stage 1's own) and from the
# pull stage's starts (20 episodes each)
S20="{sb3_plan.wrappers.ScriptedStartWrapper: {controller: fetch_rake, min_steps: 20, max_steps: 75, prob: 1.0}}"
stage_traces() {  # the output files' name, the stage's tag part, the save (thousands), the starts' wrapper and name
  for s in 0 1 2; do (cd benchmarks && C="--trial ../$T/ddpg-entities+$TAGP+$2/kappa0/seed$s --checkpoint ${3}000" \
    && Q=$O/FetchToolUse_${1}_seed${s}_${3}k
    OMP_NUM_THREADS=1 ../$PY trace_episode.py $C --episodes 20 --summary > ${Q}_20_episodes.txt
    OMP_NUM_THREADS=1 ../$PY trace_episode.py $C --episodes 20 --summary --add-wrapper "$4" > ${Q}_from_${5}_starts.txt
    OMP_NUM_THREADS=1 ../$PY trace_episode.py $C --episodes 20 --summary --add-wrapper "$PS" > ${Q}_from_pull_starts.txt); done
}
stage_traces starts20 starts20 100 "$S20" own
for k in 140 180; do stage_traces reverse starts20+starts1 $k "$SC" scripted; done
# then half of them after 15-45 scripted steps (the held rake's carry past the block and behind it) and half from
# the usual start, from 180k, to 220k
reverse_stage starts20+starts1+carry $T/ddpg-entities+$TAGP+starts20+starts1 180000 220000 15 0.5 45
# its saves from the usual start (20 episodes)
for k in 200 220; do for s in 0 1 2; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py \
  --trial ../$T/ddpg-entities+$TAGP+starts20+starts1+carry/kappa0/seed$s --checkpoint ${k}000 --episodes 20 --summary \
  > $O/FetchToolUse_carry_seed${s}_${k}k_20_episodes.txt); done; done

# --- session 32: a reverse curriculum in plan steps (sb3_plan.callbacks.PlanStepCurriculum) from the pull stage's
# 60k saves: training episodes start where the scripted run leaves 1 plan step, half at the frontier and half over the
# steps after it; the frontier moves one plan step back once 50 % of the last 30 episodes started there succeed
# (120k, to 180k: stage 2's budget)
CB="{sb3_plan.callbacks.PlanStepCurriculum: {threshold: 0.5, window: 30}}" \
  reverse_stage plan_steps $T/ddpg-entities+$TAGP 60000 180000 1 0
# stopped at 100k: the frontier stayed at 2 plan steps left from 64k on every seed. There the pull's legs lose
# the grasp point along z (rake_probe.py --losses from those starts), and the same 80k agents with a 4 cm gripper
# threshold at evaluation solve 65 %, 65 %, 80 % of them against 25 %, 15 %, 80 % (trace_episode.py below).
plan_starts() {  # the wrapper that starts every episode where the scripted run leaves $1 plan steps
  local zeros=""; for ((i = 1; i < $1; i++)); do zeros+="0, "; done
  echo "{sb3_plan.wrappers.ScriptedStartWrapper: {controller: fetch_rake, max_steps: 75, plan_starts: [${zeros}1]}}"
}
R2=$(plan_starts 2)
for s in 0 1 2; do (cd benchmarks && C="--trial ../$T/ddpg-entities+$TAGP+plan_steps/kappa0/seed$s --checkpoint 80000" \
  && Q=$O/FetchToolUse_plan_steps_seed${s}_80k_from_2_left
  OMP_NUM_THREADS=1 ../$PY rake_probe.py $C --episodes 20 --losses --add-wrapper "$R2" > ${Q}_losses.txt
  for g in 0.02 0.04; do OMP_NUM_THREADS=1 ../$PY trace_episode.py $C --episodes 20 --summary --add-wrapper "$R2" \
    --wrapper-kwargs "domain_kwargs={grasp: true, thresholds: {fingers: 0.01, gripper: $g}, detour: 0.2, pull_step: 0.15}" \
    > ${Q}_gripper_${g}.txt; done); done
# the scripted controller through both domains (50 episodes each)
for g in 0.02 0.04; do OMP_NUM_THREADS=1 $PY benchmarks/oracle.py --env sb3_plan/FetchToolUse-v0 --episodes 50 \
  --domain-kwargs grasp=true "thresholds={fingers: 0.01, gripper: $g}" detour=0.2 pull_step=0.15 \
  > docs/results/grasp/FetchToolUse_oracle_gripper_${g}.json; done
# So: the curriculum forked from its 100k saves with the gripper's threshold at 4 cm
CB="{sb3_plan.callbacks.PlanStepCurriculum: {threshold: 0.5, window: 30}}" GRIP=0.04 \
  reverse_stage plan_steps+grip4 $T/ddpg-entities+$TAGP+plan_steps 100000 180000 1 0
# its 180k saves: 20 episodes from the usual start (with why the plan fell back from a rake step), and from starts
# 2 and 4 plan steps from the end
for s in 0 1 2; do (cd benchmarks && C="--trial ../$T/ddpg-entities+$TAGP+plan_steps+grip4/kappa0/seed$s --checkpoint 180000" \
  && Q=$O/FetchToolUse_plan_steps_grip4_seed${s}_180k
  OMP_NUM_THREADS=1 ../$PY trace_episode.py $C --episodes 20 --summary > ${Q}_20_episodes.txt
  OMP_NUM_THREADS=1 ../$PY rake_probe.py $C --episodes 20 --losses > ${Q}_losses.txt
  for r in 2 4; do OMP_NUM_THREADS=1 ../$PY trace_episode.py $C --episodes 20 --summary --add-wrapper "$(plan_starts $r)" \
    > ${Q}_from_${r}_left.txt; done); done
# the plan's length at the usual start under arm 2's domain (100 resets): 41 of 6 steps, 59 of 7
OMP_NUM_THREADS=1 $PY -c "
import gymnasium as gym, numpy as np, sb3_plan, sb3_plan.domains as d
from sb3_plan.wrappers import PlannerSubgoalWrapper
kw = dict(grasp=True, thresholds={'fingers': 0.01, 'gripper': 0.04}, detour=0.2, pull_step=0.15)
env = PlannerSubgoalWrapper(gym.make('sb3_plan/FetchToolUse-v0'), d.for_env('sb3_plan/FetchToolUse-v0', **kw))
print(np.bincount([env.reset(seed=i)[1]['plan_length'] for i in range(100)]))"
hundred_episodes() {  # the trial's tag part, the save (thousands), the output files' name: 100 usual-start episodes
  # per seed ($SEEDS, else 0 1 2); a fourth argument names the files' suffix (else 100_episodes) and the rest go to
  # trace_episode.py
  local tag=$1 k=$2 name=$3 suffix=${4:-100_episodes}
  shift $(($# < 4 ? $# : 4))
  for s in ${SEEDS:-0 1 2}; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --checkpoint ${k}000 \
    --episodes 100 --summary "$@" --trial ../$T/ddpg-entities+$TAGP+$tag/kappa0/seed$s \
    > $O/FetchToolUse_${name}_seed${s}_${k}k_${suffix}.txt); done
}
# the 180k saves from the usual start, 100 episodes each
hundred_episodes plan_steps+grip4 180 plan_steps_grip4
# the curriculum's last stage from the 180k saves: the frontier set at 7 steps left, the usual start for every
# episode (plans of 6-7 steps), half the episodes there and half over the later steps; 30k, to 210k
CB="{sb3_plan.callbacks.PlanStepCurriculum: {threshold: 0.5, window: 30, steps_left: 7}}" GRIP=0.04 \
  reverse_stage plan_steps+grip4+last $T/ddpg-entities+$TAGP+plan_steps+grip4 180000 210000 1 0
# its 210k saves from the usual start, 100 episodes each
hundred_episodes plan_steps+grip4+last 210 plan_steps_last

# --- session 33: the last stage's final goal. Its agents end most episodes with the plan done under the run's 4 cm
# gripper threshold, the gripper 2-4 cm from the grasp point, where the env's success asks for 2 cm (100 episodes
# per seed at 210k, trace_episode.py --final-gap) ---
final_gap() { hundred_episodes "$1" "$2" "$3" final_gap --final-gap; }  # the same, with trace_episode.py --final-gap
final_gap plan_steps+grip4+last 210 plan_steps_last
final_gap plan_steps+grip4 180 plan_steps_grip4
# the scripted controller through the hold's domain (50 episodes)
OMP_NUM_THREADS=1 $PY benchmarks/oracle.py --env sb3_plan/FetchToolUse-v0 --episodes 50 \
  --domain-kwargs grasp=true "thresholds={fingers: 0.01}" detour=0.2 pull_step=0.15 hold_radius=0.04 \
  > docs/results/grasp/FetchToolUse_oracle_hold_0.04.json
# the last stage run on from its 210k saves (the control), and beside it, forked from the same saves, the gripper
# slot back at the env's 2 cm and the hold at 4 cm (tool_use.domain(hold_radius=0.04)): both to 330k, six at a time;
# the control stopped at 230k (its saves resume), the hold arm 30-40 points ahead of it at 220k on every seed
CB="{sb3_plan.callbacks.PlanStepCurriculum: {threshold: 0.5, window: 30, steps_left: 7}}" GRIP=0.04 \
  reverse_stage plan_steps+grip4+last $T/ddpg-entities+$TAGP+plan_steps+grip4 180000 330000 1 0 &
CB="{sb3_plan.callbacks.PlanStepCurriculum: {threshold: 0.5, window: 30, steps_left: 7}}" HOLD=0.04 \
  reverse_stage plan_steps+grip4+last+hold4 $T/ddpg-entities+$TAGP+plan_steps+grip4+last 210000 330000 1 0
wait
# the control's 230k saves, 100 usual-start episodes each
final_gap plan_steps+grip4+last 230 plan_steps_last
# the hold arm's 250k saves, 100 usual-start episodes each
final_gap plan_steps+grip4+last+hold4 250 hold_radius
# and its 310k saves (it stopped at 315-318k and was resumed from them to its 330k budget by the command above)
final_gap plan_steps+grip4+last+hold4 310 hold_radius

# --- session 34: the hold arm past its 330k budget, and beside it the same arm acting with a 10k-step average of its
# actor's weights (AveragedActorCallback), forked from the hold arm's 330k saves; both to 380k, three at a time, the
# averaged arm first (the extension prunes the 330k saves' replay buffers when it ends) ---
PSC="{sb3_plan.callbacks.PlanStepCurriculum: {threshold: 0.5, window: 30, steps_left: 7}}"
AVG="$PSC, {sb3_plan.callbacks.AveragedActorCallback: {horizon: 10000}}"
CB=$AVG HOLD=0.04 reverse_stage plan_steps+grip4+last+hold4+averaged10k $T/ddpg-entities+$TAGP+plan_steps+grip4+last+hold4 \
  330000 380000 1 0
CB=$PSC HOLD=0.04 reverse_stage plan_steps+grip4+last+hold4 $T/ddpg-entities+$TAGP+plan_steps+grip4+last 210000 380000 1 0
# both arms' 380k saves, 100 usual-start episodes each
final_gap plan_steps+grip4+last+hold4+averaged10k 380 hold_averaged
final_gap plan_steps+grip4+last+hold4 380 hold_radius
# the averaged arm's seed 0 at 350k and 370k, and at 370k and 380k its success by the rake's start in y (below 0.75
# and the rest: trace_episode.py --split)
for k in 350 370; do SEEDS=0 final_gap plan_steps+grip4+last+hold4+averaged10k $k hold_averaged; done
for k in 370 380; do
  SEEDS=0 hundred_episodes plan_steps+grip4+last+hold4+averaged10k $k hold_averaged split_rake_y --split rake 1 0.75; done
# the averaged arm run on past its budget, 380k to 400k (its command above with --steps 400000; it continues from its
# 380k final save), and seed 0's 400k save by the rake's start in y
CB=$AVG HOLD=0.04 reverse_stage plan_steps+grip4+last+hold4+averaged10k $T/ddpg-entities+$TAGP+plan_steps+grip4+last+hold4 \
  330000 400000 1 0
SEEDS=0 hundred_episodes plan_steps+grip4+last+hold4+averaged10k 400 hold_averaged split_rake_y --split rake 1 0.75

# --- session 35: the zoo's MLP (348x3 for the tool use, the relational arm's clamp and action_l2) through the same
# chain of stages, each at the relational arm's budget: the pull stage from scratch to 60k, the plan-step curriculum at
# 2 cm to 100k, at 4 cm to 180k, its last stage to 210k, the hold arm to 330k and the averaged arm to 380k ---
MLP="net_arch=[348, 348, 348], target_q_bounds=(-50, 0), action_l2=1.0"
TAGM=mlp+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage
pull_stage planned "$MLP" 60000 $TAGM
M=$T/ddpg-planned+$TAGM
mlp_stage() { NET=$MLP VARIANT=planned BASE=$TAGM reverse_stage "$@"; }  # reverse_stage's arguments
PS1="{sb3_plan.callbacks.PlanStepCurriculum: {threshold: 0.5, window: 30}}"  # from 1 step left, as session 32's
CB=$PS1 mlp_stage plan_steps $M 60000 100000 1 0
CB=$PS1 GRIP=0.04 mlp_stage plan_steps+grip4 $M+plan_steps 100000 180000 1 0
# (stopped at 140k at the session's end; its saves, in runs/ and not kept, did not reach session 36's checkout, so
# the chain runs again from the pull stage)
CB=$PSC GRIP=0.04 mlp_stage plan_steps+grip4+last $M+plan_steps+grip4 180000 210000 1 0
CB=$PSC HOLD=0.04 mlp_stage plan_steps+grip4+last+hold4 $M+plan_steps+grip4+last 210000 330000 1 0
CB=$AVG HOLD=0.04 mlp_stage plan_steps+grip4+last+hold4+averaged10k $M+plan_steps+grip4+last+hold4 330000 380000 1 0
# the curriculum's frontier in both agents' 2 cm and 4 cm stages (train.log's curriculum/steps_left; the committed
# files were written with the MLP's 4 cm stage stopped at 140k)
for a in planned+mlp entities+relational; do OMP_NUM_THREADS=1 $PY benchmarks/curriculum_frontier.py \
  $T/ddpg-$a+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps{,+grip4}/kappa0/seed{0,1,2} \
  > docs/results/grasp/FetchToolUse_frontier_${a#*+}.txt; done

# --- session 36: perceptual noise (the seed paper's: per dimension Gaussian, std kappa x the interquartile range) ---
# The kept 1M two-block agents (hover arm, trained noise-free) on FetchStack2 at noise 0-8 %, with and without the
# planner's replan_patience=5, 50 episodes per seed and cell
K=docs/results/agents/FetchStackMix2-v0_relational_lift_column_hover_1M
noise_cell() {  # SEED KAPPA PATIENCE COUNT [more trace_episode.py arguments]
  local s=$1 k=$2 p=$3 n=$4; shift 4
  (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$K/seed$s --checkpoint final --episodes 50 \
    --summary --progress-skipping "lift_from_|move_o\d+_over_" --env-kwargs "counts=[$n]" settle_steps=2 \
    settle_actions=move_o "domain_kwargs={lift: 0.1, hover: 0.12}" kappa=$k replan_patience=$p "$@" \
    > ../docs/results/noise/FetchStack${n}_hover_1M_seed${s}_kappa${k}_patience${p}.txt)
}
for k in 0 0.01 0.02 0.04; do for p in 0 5; do for s in 0 1 2; do noise_cell $s $k $p 2; done; done; done
for k in 0.06 0.08; do for p in 5 10; do for s in 0 1 2; do noise_cell $s $k $p 2; done; done; done
# seed 2's agent at 4 % without the patience, 4 episodes traced (the planner's S at each change)
(cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$K/seed2 --checkpoint final --episodes 4 --atoms \
  --env-kwargs "counts=[2]" settle_steps=2 settle_actions=move_o "domain_kwargs={lift: 0.1, hover: 0.12}" kappa=0.04 \
  replan_patience=0 > ../docs/results/noise/FetchStack2_hover_1M_seed2_kappa0.04_patience0_trace.txt)
# the same agents zero-shot on three blocks (never trained on three), noise-free and at 4 %
for k in 0 0.04; do for s in 0 1 2; do noise_cell $s $k 5 3 --task sb3_plan/FetchStackMix-v0 --carry fetch_blocks; done; done
# the kept FetchStack1 agents (the relational agent, placements settling, 300k)
K1=docs/results/agents/FetchStack1-v0_relational_settle_placements
for k in 0 0.04; do for p in 0 5; do for s in 0 1 2; do
  (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$K1/seed$s --checkpoint final --episodes 50 \
    --summary --kappa $k --wrapper-kwargs replan_patience=$p \
    > ../docs/results/noise/FetchStack1_relational_seed${s}_kappa${k}_patience${p}.txt); done; done; done
# Trained and evaluated at 4 %: the main job (FetchPickAndPlace, DDPG through the planner) with replan_patience=5
$G --num-cpus 3 --tasks FetchPickAndPlace-v4 --variants planned --kappas 0.04 --seeds 0 1 2 --steps 200000 \
  --checkpoint-freq 25000 --wrapper-kwargs replan_patience=5
# its 200k agents kept, and each on 50 episodes with the noise and without (its patience kept)
KP=docs/results/agents/FetchPickAndPlace-v4_kappa0.04_patience5
$PY benchmarks/keep_agents.py --seeds 0 1 2 --trial "runs/grid/FetchPickAndPlace-v4/ddpg-planned+replan_patience=5/kappa0.04/seed{seed}" \
  --out "$KP/seed{seed}"
for s in 0 1 2; do for k in 0 0.04; do (cd benchmarks && OMP_NUM_THREADS=1 ../$PY trace_episode.py --trial ../$KP/seed$s \
  --checkpoint final --episodes 50 --summary --kappa $k \
  > ../docs/results/noise/FetchPickAndPlace_trained_kappa0.04_patience5_seed${s}_kappa${k}.txt); done; done
# the same with the noise on the env's observation only: the achieved goal (the abstraction, the grounding, HER's
# rewards and the positions the policy reads there) noise-free
$G --num-cpus 3 --tasks FetchPickAndPlace-v4 --variants planned --kappas 0.04 --seeds 0 1 2 --steps 150000 \
  --checkpoint-freq 25000 --tag replan_patience5+observation_noise_only \
  --hyperparams "env_wrapper=[{sb3_plan.wrappers.ObservationNoiseWrapper: {kappa: 0.04, keys: [observation]}}, {sb3_plan.wrappers.PlannerSubgoalWrapper: {replan_patience: 5}}]"
