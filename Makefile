# repro: reproduce Hyon & Cheng (2006) on DART.  `make help` lists the targets.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
export MPLBACKEND := Agg

.PHONY: help setup test test-slow mutations reproduce-all verify bench clean robustness evaluation

help:            ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/:.*## /\t/' | expand -t 18

$(STAMP): requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.lock
	$(BIN)/python -m pip install --quiet --no-deps -e .
	touch $(STAMP)

setup: $(STAMP)  ## create .venv and install the pinned dependencies (only)

verify: $(STAMP)  ## symbolic checks of J_S, the GAF and the distribution; writes runs/verify.json
	$(BIN)/repro verify --json runs/verify.json

test: $(STAMP) verify  ## run the symbolic checks, then the test suite (fast; slow simulations excluded)
	$(BIN)/python -m pytest -q

test-slow: $(STAMP)  ## run only the slow, long-horizon tests
	$(BIN)/python -m pytest -q -m slow

mutations: $(STAMP)  ## negate each control term's sign in turn (both loops) and show a physical test catches it
	$(BIN)/python -m repro.mutations

bench: $(STAMP)  ## time bare DART steps, the closed loop, each config's real-time factor and the QP step per tick; writes runs/bench.json
	$(BIN)/repro bench --json runs/bench.json

reproduce-all: $(STAMP)  ## run every figure config, regenerate figures/, REPORT.md and README.md's results
	$(BIN)/repro reproduce-all $(if $(FORCE),--force,) --readme

ROBUSTNESS := $(wildcard configs/studies/robustness*.yaml)
robustness: $(STAMP)  ## rerun the robustness studies (issue 24, ~25 min on 2 cores) and copy their results to data/studies/
	for s in $(ROBUSTNESS); do n=$$(basename $$s .yaml); $(BIN)/repro sweep $$s --workers 2 && cp runs/studies/$$n/results.csv data/studies/$$n.csv || exit 1; done

EVALUATION := push_offsets push_phase_speed_walking speed_reference push_map_walking speed_rate_search stepping_speed_search stepping_push_search yaw_gain_search_speed_walking yaw_gain_search_push_walking moment_speed_search moment_push_search moment_search_speed_walking sole_attitude_search_speed_walking sole_attitude_search_push_walking stepping_gait_speed_search stepping_gait_push_search moment_fit_speed_search moment_fit_push_search swing_ff_speed_search swing_ff_push_search moment_push_search_fig12 moment_search_push_walking_stepping bias_search_fig12_stepping swing_bound_speed_search swing_bound_push_search gait_search_push_walking_stepping fast_rate_search_stepping ankle_damping_speed_search ankle_damping_push_search speed_rate_slow_search speed_loop_search fast_gait_speed_search fast_gait_push_search push_map_walking_stepping speed_loop_bias_speed_search speed_loop_bias_push_search flat_swing_speed_search flat_swing_push_search ankle_damper_speed_search ankle_damper_push_search min_step_speed_search min_step_push_search trunk_estimate_speed_search trunk_estimate_push_search trunk_estimate_schedule_search push_offsets_stepping push_phase_speed_walking_stepping speed_reference_stepping sole_bound_schedule_search sole_bound_schedule_search_swc sole_bound_speed_search sole_bound_push_search sole_bound_speed_search_swc sole_bound_push_search_swc sole_bound_gait_search sole_bound_offsets_stepping sole_bound_offsets sole_bound_phase_speed_walking sole_bound_speed_reference sole_bound_gait_offsets_stepping sole_bound_landing_search sole_bound_landing_search_swc sole_bound_landing_offsets sole_bound_landing_offsets_stepping sole_bound_push_map sole_bound_push_map_stepping sole_excess_schedule_search sole_excess_schedule_search_swc sole_excess_speed_search sole_excess_push_search sole_excess_speed_search_swc sole_excess_push_search_swc ankle_bound_speed_search ankle_bound_push_search ankle_bound_schedule_search ankle_bound_schedule_search_swc ankle_bound_speed_search_swc ankle_bound_push_search_swc ankle_bound_offsets_stepping ankle_bound_offsets ankle_bound_phase_speed_walking ankle_bound_speed_reference torso_yaw_schedule_search torso_yaw_schedule_search_bound torso_yaw_schedule_search_swc torso_yaw_speed_search torso_yaw_push_search torso_yaw_speed_search_swc torso_yaw_push_search_swc torso_yaw_offsets speed_keeping_schedule_search speed_keeping_offsets_stepping freeze_schedule_search freeze_offsets_stepping unfreeze_schedule_search unfreeze_offsets_stepping unfreeze_speed_search unfreeze_push_search kept_speed_schedule_search kept_speed_offsets_stepping torso_counter_limit_schedule_search step_time_schedule_search landing_hold_schedule_search pelvis_hold_schedule_search pelvis_excess_schedule_search pelvis_hold_offsets_stepping speed_loop_schedule_search speed_loop_offsets_stepping pelvis_damping_schedule_search torso_counter_schedule_search inner_step_schedule_search dcm_lateral_schedule_search dcm_lateral_offsets_stepping torso_gain_schedule_search pelvis_stiffness_schedule_search step_delay_schedule_search step_delay_offsets_stepping sole_attitude_schedule_search lift_time_schedule_search com_height_schedule_search com_height_offsets_stepping lateral_step_speed_search lateral_step_push_search lateral_step_speed_reference lateral_step_phase_speed_walking swing_bound_fig12_speed_search swing_bound_fig12_push_search torso_gain_low_schedule_search torso_damping_offsets_stepping min_step_schedule_search combined_schedule_search push_phase_speed_map_stepping fast_push_search fast_speed_search fast_step_speed_reference fast_step_speed_map fast_step_phase_speed_walking slow_push_search slow_push_search_fig12 swing350_speed_reference swing350_speed_map swing350_phase_speed_walking swing_bound_schedule_search yaw_bound_speed_search yaw_bound_push_search yaw_bound_schedule_search sole_heading_schedule_search sole_heading_offsets_stepping sole_heading_speed_search sole_heading_push_search sole_heading_offsets56 rescreen_schedule_search rescreen_offsets_stepping outward_schedule_search outward_speed_search outward_push_search outward_offsets_stepping lateral_round_schedule_search low_com_speed_search low_com_push_search
evaluation: $(STAMP)  ## rerun the walking evaluation studies (issue 20: schedule offsets, Fig. 12 push instants and speeds, push-recovery map, the stepping layer's searches; ~45 min on 1 core) and what the schedule asks of model I (repro.feasibility, about 30 min), and copy their results to data/studies/
	for n in $(EVALUATION); do $(BIN)/repro sweep configs/studies/$$n.yaml --workers 1 && cp runs/studies/$$n/results.csv data/studies/$$n.csv || exit 1; done
	$(BIN)/python -m repro.feasibility && cp runs/feasibility/feasibility_*.csv data/studies/

clean:           ## remove fresh run output (never data/reference)
	rm -rf runs
