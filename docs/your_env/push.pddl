; FetchPush as two steps: put the gripper behind the block, then push the block to its target.
; The push says where the block ends and nothing of where the gripper does.
(define (domain push)
  (:requirements :strips)
  (:predicates (gripper_behind_block) (block_at_target))
  (:action move_gripper_behind_block
    :parameters ()
    :precondition (and)
    :effect (gripper_behind_block))
  (:action push_block_to_target
    :parameters ()
    :precondition (gripper_behind_block)
    :effect (and (block_at_target) (not (gripper_behind_block)))))
