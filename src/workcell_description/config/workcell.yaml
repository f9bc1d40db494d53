# The default workcell: a 3 x 3 bin with mixed labels on the tabletop in front of the arm.
# Schema: interface.md ("Files") plus this project's extensions, documented in the package README:
#   compartment_size, table, areas and robot.
# The centre of compartment-R-C is pose + R(theta) * ((C - (cols+1)/2) * pitch.x, ((rows+1)/2 - R) * pitch.y).
workcell:
  rows: 3
  cols: 3
  pose: {x: 0.24, y: 0.0, theta: 0.0}     # centre of the bin, table frame (metres, degrees)
  pitch: {x: 0.06, y: 0.06}               # distance between compartment centres
  compartment_size: {x: 0.052, y: 0.052, depth: 0.02}   # inner size of one compartment; walls fill the rest
  compartments:                            # the label: the component types each compartment accepts
    compartment-1-1: [cylinder]
    compartment-1-2: [cylinder, box]
    compartment-1-3: [box]
    compartment-2-1: [triangle]
    compartment-2-2: [cylinder, box, triangle]
    compartment-2-3: [cylinder]
    compartment-3-1: [box]
    compartment-3-2: [triangle, cylinder]
    compartment-3-3: [triangle]

# The tabletop, table frame: objects placed outside it are refused.
table: {x_min: -0.20, x_max: 0.50, y_min: -0.40, y_max: 0.40}

# Areas on the tabletop, each a rectangle centred at (x y) with size [x, y]:
#   staging: where new spares arrive and where CSR parks components it moves out of the way
#   scrap:   where removed (failed or worn) components are put
areas:
  staging: {x: 0.10, y: 0.22, size: [0.16, 0.10]}
  scrap: {x: 0.10, y: -0.22, size: [0.16, 0.10]}
  # optional: where CSR may keep spares so that the staging area has room for the next delivery
  # (policies that stow, predictive; whoever brings spares puts them only into the staging area)
  # (between the bin and the staging area: the base turns through +-90 degrees only, so no place
  # behind the arm will do; two places)
  store: {x: 0.24, y: 0.125, size: [0.12, 0.05]}

# The arm on the table: its base (the base_link origin) and the radial band, measured from the base
# axis, in which it can grasp from above (derived from the URDF link lengths: the wrist must stay
# about 0.12 m above the tabletop; the forearm folds back no closer than min).
robot:
  base: {x: 0.0, y: 0.0, theta: 0.0}
  reach: {min: 0.12, max: 0.34}
