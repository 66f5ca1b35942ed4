# jump_ctrl process settings (docs/lcm-channels.md). The controller's own gains are in controller.yaml.
lcm_url: ""                      # empty: LCM's default (env LCM_DEFAULT_URL, else udpm://239.255.76.67:7667?ttl=0)
channels:
  fsm_command: fsm_command               # in: fsm_command_lcmt
  jump_command: jump_command             # in: jump_command_lcmt
  jump_status: jump_status               # out: jump_status_lcmt
  leg_control_data: leg_control_data     # out: leg_control_data_lcmt (Cheetah-Software name)
  leg_control_command: leg_control_command  # out: leg_control_command_lcmt (Cheetah-Software name)
  state_estimator: state_estimator       # out: state_estimator_lcmt (Cheetah-Software name)
publish_rates_hz:                # robot-time rates; 0 = off. Status is also sent after every command.
  jump_status: 20
  leg_control_data: 100
  leg_control_command: 100
  state_estimator: 100
max_messages_per_tick: 4         # commands handled between two control ticks (a flood cannot stall the loop)
subscription_queue_capacity: 16  # LCM keeps at most this many unhandled messages per channel, drops the rest
overrun_warning_interval: 1.0    # s, at most one overrun warning per interval (with the count)
realtime: true                   # true: fixed absolute-time rate; false: as fast as possible (simulation)
scheduling:                      # real-time setup of the process (docs/controller.md "Real time"); a failed call stops the start
  fifo_priority: 0               # 1-99: SCHED_FIFO at that priority (jump_ctrl --rt-priority N); 0: default scheduler
  cpu: -1                        # >= 0: pin to that CPU (--cpu K); -1: any
  mlockall: false                # true: mlockall(MCL_CURRENT | MCL_FUTURE) (--mlockall)
command_auth:                    # docs/security.md
  key_file: ""                   # HMAC key (jump_cmd keygen FILE), relative to this folder; "" = no key: jump_ctrl
                                 # then accepts only damping from LCM (--key FILE sets one, --insecure accepts all)
  timestamp_window: 0.5          # s, a command whose timestamp differs more from the controller's clock is refused
# online_planning: true         # plan a task the library misses when jump_cmd asks (--online; docs/library.md
                                 # "Online planning"); absent: on with --backend sim, off with can and test
online_planning_budget: 0        # evaluations of an online plan; 0 = the planner config's (warm_start.budget)
