# fsm_states: filled in by its issue.
