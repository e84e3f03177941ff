# Road rules for vehicles (config/access.yaml): which OSM access tags and limits speak for which vehicle, and
# which barriers a vehicle passes. The vehicle files (config/vehicles/*.yaml) name the categories a vehicle
# counts as (access_categories) and the permits it holds (access_permits, none by default).
#
# categories: the OSM access tags (wiki.openstreetmap.org/wiki/Key:access, land-based transportation), each
#   with the more general tag it falls back to. For a vehicle the most specific tag present decides: for a
#   truck counting as [hgv, goods] the order is hgv, goods, motor_vehicle, vehicle, access, so
#   access=no + hgv=yes is open and motor_vehicle=yes + hgv=no closed. A permit category (agricultural,
#   forestry, emergency) the vehicle holds is asked first.
categories:
  access: ""
  vehicle: access
  motor_vehicle: vehicle
  motorcar: motor_vehicle
  hgv: motor_vehicle
  goods: motor_vehicle
  agricultural: motor_vehicle
  forestry: motor_vehicle
  emergency: access

# limits: the categories (any of them) a limit tag binds. maxweight:hgv binds only vehicles counting as hgv.
limits:
  maxweight: [vehicle]
  maxweight:hgv: [hgv]
  maxweightrating: [vehicle]
  maxaxleload: [vehicle]
  maxheight: [vehicle]
  maxwidth: [vehicle]
  maxlength: [vehicle]
  bridge:maxweight: [vehicle]
  maxweight:military: [vehicle]      # binds only vehicles with a military_load_class

# maxheight=default means the legal default height (Germany, StVZO section 32: 4 m); maxheight=below_default a
# clearance below it whose value is not signed: a vehicle at least this high may not pass, a lower one gets a
# warning on its route.
maxheight_default_m: 4.0

# barriers: barrier=* node types a vehicle passes unless the node's own access tags say otherwise
# (barrier=gate + access=private is closed without the private permit; barrier=bollard + hgv=yes is open).
# A barrier type listed in neither list is counted at import and treated as closed (unknown_passable).
barriers:
  passable: [gate, lift_gate, swing_gate, sliding_gate, cattle_grid, toll_booth, border_control, entrance,
             height_restrictor, hampshire_gate, coupure, sally_port, spikes]
  closed: [bollard, block, chain, kissing_gate, stile, cycle_barrier, motorcycle_barrier, jersey_barrier,
           rope, log, debris, bar, turnstile, full-height_turnstile, kerb, wedge, planter, barrier_board,
           bump_gate, horse_stile, "yes"]
  unknown_passable: false
