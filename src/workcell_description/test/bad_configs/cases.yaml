# Every bad description file and what both loaders (Python and C++) must say about it:
# the error names the file, the dotted key, and contains the problem text.
# kind: which loader reads it; workcell files are checked against config/component_types.yaml.
cases:
  - file: types_missing_mttf.yaml
    kind: component_types
    key: "component_types.cylinder.mttf"
    problem: "missing key"
  - file: types_negative_mttf.yaml
    kind: component_types
    key: "component_types.box.mttf"
    problem: "must be positive"
  - file: types_negative_self_test.yaml
    kind: component_types
    key: "component_types.box.failure.self_test"
    problem: "must not be negative"
  - file: types_nan_mttf.yaml
    kind: component_types
    key: "component_types.triangle.mttf"
    problem: "must be a finite number"
  - file: types_zero_size.yaml
    kind: component_types
    key: "component_types.cylinder.size[0]"
    problem: "must be positive"
  - file: types_size_length.yaml
    kind: component_types
    key: "component_types.box.size"
    problem: "expected 3 numbers for a box"
  - file: types_unknown_shape.yaml
    kind: component_types
    key: "component_types.triangle.shape"
    problem: "unknown shape 'sphere'"
  - file: types_unknown_distribution.yaml
    kind: component_types
    key: "component_types.box.failure.distribution"
    problem: "unknown distribution 'lognormal'"
  - file: types_weibull_without_shape.yaml
    kind: component_types
    key: "component_types.cylinder.failure.shape"
    problem: "missing key"
  - file: types_no_root.yaml
    kind: component_types
    key: "component_types"
    problem: "missing key"
  - file: workcell_unknown_type.yaml
    kind: workcell
    key: "workcell.compartments.compartment-1-2"
    problem: "unknown type 'sphere'"
  - file: workcell_overlap.yaml
    kind: workcell
    key: "workcell.compartment_size.x"
    problem: "compartments overlap"
  - file: workcell_out_of_reach.yaml
    kind: workcell
    key: "workcell.compartments.compartment-1-2"
    problem: "out of the arm's reach"
  - file: workcell_area_out_of_reach.yaml
    kind: workcell
    key: "areas.staging"
    problem: "out of the arm's reach"
  - file: workcell_area_overlaps_bin.yaml
    kind: workcell
    key: "areas.staging"
    problem: "overlaps the bin"
  - file: workcell_store_overlaps_staging.yaml
    kind: workcell
    key: "areas.store"
    problem: "overlaps the staging area"
  - file: workcell_missing_pitch.yaml
    kind: workcell
    key: "workcell.pitch"
    problem: "missing key"
  - file: workcell_unlabelled.yaml
    kind: workcell
    key: "workcell.compartments.compartment-3-3"
    problem: "missing key"
  - file: workcell_bad_compartment_id.yaml
    kind: workcell
    key: "workcell.compartments.compartment-4-1"
    problem: "not a compartment of a 3 x 3 bin"
  - file: workcell_zero_rows.yaml
    kind: workcell
    key: "workcell.rows"
    problem: "must be at least 1"
  - file: workcell_component_too_big.yaml
    kind: workcell
    key: "workcell.compartments.compartment-1-2"
    problem: "type 'box' (footprint 0.038 m) does not fit"
  - file: workcell_reach_inverted.yaml
    kind: workcell
    key: "robot.reach.max"
    problem: "must be greater than min"
  - file: scenario_unknown_type.yaml
    kind: scenario
    key: "scenario.initial_objects[0].type"
    problem: "unknown type 'sphere'"
  - file: scenario_off_table.yaml
    kind: scenario
    key: "scenario.initial_objects[7]"
    problem: "off the table"
  - file: scenario_unknown_compartment.yaml
    kind: scenario
    key: "scenario.initial_objects[4].compartment"
    problem: "unknown compartment 'compartment-5-5'"
  - file: scenario_double_install.yaml
    kind: scenario
    key: "scenario.initial_objects[2].compartment"
    problem: "compartment-1-2 already holds box-1"
  - file: scenario_missing_duration.yaml
    kind: scenario
    key: "scenario.duration"
    problem: "missing key"
  - file: scenario_unknown_action.yaml
    kind: scenario
    key: "scenario.events[0].action"
    problem: "unknown action 'explode'"
  - file: scenario_negative_rate.yaml
    kind: scenario
    key: "scenario.spare_supply.rate"
    problem: "must not be negative"
  - file: scenario_missing_file.yaml
    kind: scenario
    key: "scenario.workcell"
    problem: "file not found"
  - file: scenario_nan_pose.yaml
    kind: scenario
    key: "scenario.initial_objects[8].x"
    problem: "must be a finite number"
  - file: types_duplicate_key.yaml
    kind: component_types
    key: "(file)"
    problem: "duplicate key 'mttf'"
