# Every figure in docs/results.md and docs/notebook.md: python benchmarks/plot_results.py --figures docs/results/figures.yml
# (each entry draws success_<task>_<suffix>.png and, where logged, subgoals_ and progress_ figures, from docs/results/logs/;
# plan_steps: the dashed full-solution line, where the variants' domain plans more steps than the task's default)
- suffix: ""  # every run
- suffix: clipq
  tasks: [FetchPickAndPlace-v4, sb3_plan/FetchStack1-v0]
  variants: [planned, plain, planned+clipq, plain+clipq, planned+reground_reached=True+clipq, planned+clipq+l2]
- suffix: atoms
  tasks: [FetchPickAndPlace-v4, sb3_plan/FetchStack1-v0]
  variants: [planned+clipq, plain+clipq, planned+reach_requires_atoms=True+clipq, planned+clipq+rand30,
             planned+clipq+from_pnp, planned+reach_requires_atoms=True+clipq+from_pnp]
- suffix: widen
  tasks: [sb3_plan/FetchStack2-v0]
  variants: [planned+reach_requires_atoms=True+clipq, planned+reach_requires_atoms=True+clipq+focus,
             planned+reach_requires_atoms=True+clipq+from_stack1, planned+reach_requires_atoms=True+clipq+g98+from_stack1,
             planned+reach_requires_atoms=True+clipq+g98+lr3e-4+from_stack1,
             planned+reach_requires_atoms=True+clipq+g98+lr1e-4+from_stack1,
             planned+reach_requires_atoms=True+clipq+g98+lr1e-4+focus+from_stack1]
- suffix: gs50
  tasks: [sb3_plan/PointFourRooms-v0]
  variants: [planned+clipq, plain+clipq, planned+clipq+gs50]
- suffix: noise
  tasks: [sb3_plan/FetchStack2-v0]
  variants: [planned+reach_requires_atoms=True+clipq+g98+lr1e-4+focus+from_stack1,
             planned+reach_requires_atoms=True+replan_patience=5+clipq+g98+lr1e-4+focus+from_stack1]
- suffix: fixes
  tasks: [sb3_plan/FetchStack2-v0]
  kappas: [0]
  variants: [planned+reach_requires_atoms=True+clipq+g98+lr1e-4+focus+from_stack1,
             planned+reach_requires_atoms=True+clipq+g98+lr1e-4+focus+from_stack1+long,
             planned+reach_requires_atoms=True+clipq+g98+lr1e-4+tau+focus+from_stack1,
             planned+reach_requires_atoms=True+clipq+g98+lr1e-4+focus+warm15k+from_stack1]
- suffix: tau
  tasks: [sb3_plan/PointFourRooms-v0]
  variants: [planned+clipq, planned+clipq+gs50, planned+clipq+tau]
- suffix: attention
  tasks: [FetchPickAndPlace-v4, sb3_plan/FetchStack1-v0]
  variants: [attention, attention+curriculum]
- suffix: curriculum
  tasks: [FetchPickAndPlace-v4, sb3_plan/FetchStack1-v0, sb3_plan/FetchStack2-v0]
  kappas: [0]
  variants: [entities+curriculum, attention+curriculum, planned+reach_requires_atoms=True+clipq,
             planned+reach_requires_atoms=True+clipq+from_pnp,
             planned+reach_requires_atoms=True+clipq+g98+lr1e-4+focus+from_stack1]
- suffix: slots
  tasks: [FetchPickAndPlace-v4]
  kappas: [0]
  variants: [planned+reach_requires_atoms=True+clipq, planned+subgoal_slots=free]
- suffix: learner
  tasks: [sb3_plan/PointFourRooms-v0]
  kappas: [0]
  variants: [ddpg-planned+clipq, ddpg-planned+clipq+tau, ddpg-planned+g98, td3-planned]
- suffix: unlearning
  tasks: [sb3_plan/PointFourRooms-v0]
  kappas: [0]
  variants: [ddpg-planned+g98, ddpg-planned+episodic, ddpg-planned+window50, ddpg-planned+g98+rand30+l2,
             ddpg-planned+g98+smooth]
- suffix: plain
  tasks: [sb3_plan/PointFourRooms-v0]
  kappas: [0]
  variants: [ddpg-planned+g98, ddpg-plain+g98, ddpg-plain+window50, ddpg-plain+clipq]
- suffix: scratch
  tasks: [sb3_plan/FetchStack1-v0]
  kappas: [0]
  variants: [planned+reach_requires_atoms=True+clipq, entities]
- suffix: sac
  tasks: [sb3_plan/PointFourRooms-v0]
  kappas: [0]
  variants: [ddpg-planned+g98, ddpg-plain+g98, sac-planned, sac-plain]
- suffix: pnp_targets
  tasks: [sb3_plan/FetchStack1-v0]
  kappas: [0]
  variants: [planned+reach_requires_atoms=True+clipq, entities, planned+pnp_targets, entities+pnp_targets]
- suffix: repeat
  tasks: [sb3_plan/PointFourRooms-v0]
  kappas: [0]
  variants: [ddpg-planned+g98, ddpg-planned+repeat4]
- suffix: relational
  tasks: [sb3_plan/FetchStack1-v0]
  kappas: [0]
  variants: [ddpg-planned+pnp_targets, ddpg-entities+pnp_targets, ddpg-entities+relational+pnp_targets,
             ddpg-entities+relational+l2+pnp_targets, sac-entities+relational+pnp_targets]
- suffix: from_pnp_targets
  tasks: [sb3_plan/FetchStack2-v0, sb3_plan/FetchStackMix2-v0]
  kappas: [0]
  variants: [ddpg-planned+from_pnp_targets, ddpg-planned+mix_from_pnp_targets]
- suffix: relational_mix
  tasks: [sb3_plan/FetchStackMix2-v0]
  kappas: [0]
  variants: [ddpg-planned+mix_from_pnp_targets, ddpg-entities+relational+l2+mix_from_stack1,
             ddpg-entities+relational+l2+masked_mix_from_stack1, ddpg-entities+relational+l2+subgoal_her+masked_mix_from_stack1]
- suffix: object_focus
  tasks: [sb3_plan/FetchStackMix2-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+masked_mix_from_stack1,
             ddpg-entities+relational+l2+subgoal_her+rand30+masked_mix_from_stack1,
             ddpg-entities+relational+l2+subgoal_her+object_focus+masked_mix_from_stack1]
- suffix: near
  tasks: [sb3_plan/FetchStackMix2-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+object_focus+masked_mix_from_stack1,
             ddpg-entities+relational+l2+subgoal_her+object_focus+near9+forked_350k]
- suffix: three_blocks
  tasks: [sb3_plan/FetchStackMix-v0]
  kappas: [0]
  variants: [ddpg-entities+from_stack2_1M, ddpg-entities+from_stack2_1M+settle2+lift10+forked_150k]
- suffix: held
  tasks: [sb3_plan/FetchStackMix2-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+object_focus+masked_mix_from_stack1,
             ddpg-entities+relational+l2+subgoal_her+object_focus+held_in_view+forked_700k]
- suffix: settle
  tasks: [sb3_plan/FetchStackMix2-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+object_focus+masked_mix_from_stack1,
             ddpg-entities+relational+l2+subgoal_her+object_focus+settle2+masked_mix_from_stack1]
- suffix: settle_reach
  tasks: [sb3_plan/FetchStack1-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+pnp_targets, ddpg-entities+settle_steps=2+relational+l2+pnp_targets,
             ddpg-entities+settle_actions=move_o+settle_steps=2+relational+l2+pnp_targets]
- suffix: settle_placements
  tasks: [sb3_plan/FetchStackMix2-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+object_focus+masked_mix_from_stack1,
             ddpg-entities+relational+l2+subgoal_her+object_focus+settle2+masked_mix_from_stack1,
             ddpg-entities+relational+l2+subgoal_her+object_focus+settle_placements+masked_mix_from_stack1,
             ddpg-entities+relational+l2+subgoal_her+object_focus+settle_placements+lift10+column12+forked_200k,
             ddpg-entities+relational+l2+subgoal_her+object_focus+settle_placements+lift10+column85_120+forked_200k]
- suffix: hover
  tasks: [sb3_plan/FetchStackMix2-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+object_focus+settle_placements+masked_mix_from_stack1,
             ddpg-entities+relational+l2+subgoal_her+object_focus+settle_placements+lift10+column85_120+forked_200k,
             ddpg-entities+relational+l2+subgoal_her+object_focus+settle_placements+lift10+column85_120+hover12+forked_200k]
- suffix: three_blocks_hover
  tasks: [sb3_plan/FetchStackMix-v0]
  kappas: [0]
  variants: [ddpg-entities+from_stack2_1M+settle2+lift10+forked_150k, ddpg-entities+hover+from_stack2_hover_1M]
- suffix: relational
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-planned+reground, ddpg-entities+relational+l2+subgoal_her+gamma98,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+toward_rake50,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50]
- suffix: own_targets
  tasks: [sb3_plan/FetchStack1-v0]
  kappas: [0]
  variants: [ddpg-planned+pnp_targets, ddpg-planned+reach_requires_atoms=True+clipq, ddpg-planned+own_targets,
             ddpg-planned+own_targets+shared_goals]
- suffix: shared_goals
  tasks: [FetchPickAndPlace-v4]
  kappas: [0]
  variants: [ddpg-planned+session23, ddpg-planned+shared_goals]
- suffix: grasp
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+grasp,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+opening]
- suffix: latch
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+opening,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch]
  plan_steps: 4  # the grasp domain's reach, grasp, rake behind the block, pull
- suffix: hold
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+replay]
  plan_steps: 4
- suffix: detour
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour,
             sac-entities+relational+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour]
  plan_steps: 5  # the detour adds the point past the block (the hold10 arm plans 4)
- suffix: legs
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour+legs15]
  plan_steps: 6  # the detour arm's 5 and one leg; a block that starts more than 30 cm from its target needs 7
- suffix: tqc
  tasks: [sb3_plan/PointFourRooms-v0]
  kappas: [0]
  variants: [sac-planned, tqc-planned+sac_settings, ddpg-planned+g98]
- suffix: averaged
  tasks: [sb3_plan/PointFourRooms-v0]
  kappas: [0]
  variants: [sac-planned, sac-planned+averaged10k, sac-plain]
- suffix: averaged
  tasks: [sb3_plan/FetchStack1-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+pnp_targets, ddpg-entities+relational+l2+pnp_targets+averaged10k]
- suffix: averaged
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour+legs15,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour+legs15+averaged10k]
  plan_steps: 6
- suffix: pull_stage
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage]
  plan_steps: 6
- suffix: reverse_curriculum
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+scripted50+between_fingers+latch+hold10+detour+legs15,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+starts20,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+starts20+starts1,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+starts20+starts1+carry]
  plan_steps: 6
- suffix: plan_step_curriculum
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+starts20+starts1,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps+grip4,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps+grip4+last]
  plan_steps: 6
- suffix: hold_radius
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps+grip4+last,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps+grip4+last+hold4]
  plan_steps: 6
- suffix: hold_averaged
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps+grip4+last+hold4,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps+grip4+last+hold4+averaged10k]
  plan_steps: 6
- suffix: mlp_chain
  tasks: [sb3_plan/FetchToolUse-v0]
  kappas: [0]
  variants: [ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps,
             ddpg-entities+relational+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps+grip4,
             ddpg-planned+mlp+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage,
             ddpg-planned+mlp+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps,
             ddpg-planned+mlp+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps+grip4]
  plan_steps: 6
- suffix: noise  # session 36: the main job trained and evaluated at 4 % noise, beside its noise-free runs
  tasks: [FetchPickAndPlace-v4]
  variants: [ddpg-planned+reach_requires_atoms=True+clipq, ddpg-planned+replan_patience=5,
             ddpg-planned+replan_patience5+observation_noise_only]
