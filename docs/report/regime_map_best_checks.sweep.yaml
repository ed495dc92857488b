# Regime map of + plasticity under the checks drive x0.99, drive x1.01, dt/2, half-step damping velocity (a cell whose locking order one changes is fragile), written by `granchain report`.
# Rerun or extend: granchain sweep regime_map_best_checks.sweep.yaml --out regime_map_best_checks.parquet
scene: paper-6
list:
- chain.spheres: 2
  horn.drive.amplitude: 4.95e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.4005526486188417e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.892114931414935e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 6.428419575519102e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 7.013539063636937e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 7.651916558851751e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 8.348399644225699e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 9.108277133404364e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 9.937319231749773e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.0841821352969109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.1828651923965584e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.2905304540921733e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.407995487266821e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.5361522743438803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.6759739866443808e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.8285223742603212e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.9949558285596752e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.1765381785465717e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.3746482878726702e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.59079052537554e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.826606188653227e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 3.0838859674209225e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 3.364583541291625e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 3.670830415236737e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 4.004952105381278e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 4.3694857980421155e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 4.7671996161048006e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.201113639040295e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.674522836179109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 6.191022087388929e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 6.754533481152732e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 7.369336097338176e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 8.040098500816591e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 8.771914192675035e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 9.570340288223895e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.0441439715505289e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.1391827254740616e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.2428719768322753e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.3559991002779127e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.4794231378849795e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.6140813223702474e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.760996194063197e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.9212833656678184e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.0961599937787193e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.286954021480908e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.4951142622178246e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.722221401500423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.97e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 4.95e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.4005526486188417e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.892114931414935e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 6.428419575519102e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 7.013539063636937e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 7.651916558851751e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 8.348399644225699e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 9.108277133404364e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 9.937319231749773e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.0841821352969109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.1828651923965584e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.2905304540921733e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.407995487266821e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.5361522743438803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.6759739866443808e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.8285223742603212e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.9949558285596752e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.1765381785465717e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.3746482878726702e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.59079052537554e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.826606188653227e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 3.0838859674209225e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 3.364583541291625e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 3.670830415236737e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 4.004952105381278e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 4.3694857980421155e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 4.7671996161048006e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.201113639040295e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.674522836179109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 6.191022087388929e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 6.754533481152732e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 7.369336097338176e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 8.040098500816591e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 8.771914192675035e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 9.570340288223895e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.0441439715505289e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.1391827254740616e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.2428719768322753e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.3559991002779127e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.4794231378849795e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.6140813223702474e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.760996194063197e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.9212833656678184e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.0961599937787193e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.286954021480908e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.4951142622178246e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.722221401500423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.97e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 4.95e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.4005526486188417e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.892114931414935e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 6.428419575519102e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 7.013539063636937e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 7.651916558851751e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 8.348399644225699e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 9.108277133404364e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 9.937319231749773e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.0841821352969109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.1828651923965584e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.2905304540921733e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.407995487266821e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.5361522743438803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.6759739866443808e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.8285223742603212e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.9949558285596752e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.1765381785465717e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.3746482878726702e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.59079052537554e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.826606188653227e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 3.0838859674209225e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 3.364583541291625e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 3.670830415236737e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 4.004952105381278e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 4.3694857980421155e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 4.7671996161048006e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.201113639040295e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.674522836179109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 6.191022087388929e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 6.754533481152732e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 7.369336097338176e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 8.040098500816591e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 8.771914192675035e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 9.570340288223895e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.0441439715505289e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.1391827254740616e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.2428719768322753e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.3559991002779127e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.4794231378849795e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.6140813223702474e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.760996194063197e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.9212833656678184e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.0961599937787193e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.286954021480908e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.4951142622178246e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.722221401500423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.97e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 4.95e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.4005526486188417e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.892114931414935e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 6.428419575519102e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 7.013539063636937e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 7.651916558851751e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 8.348399644225699e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 9.108277133404364e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 9.937319231749773e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.0841821352969109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.1828651923965584e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.2905304540921733e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.407995487266821e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.5361522743438803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.6759739866443808e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.8285223742603212e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.9949558285596752e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.1765381785465717e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.3746482878726702e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.59079052537554e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.826606188653227e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 3.0838859674209225e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 3.364583541291625e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 3.670830415236737e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 4.004952105381278e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 4.3694857980421155e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 4.7671996161048006e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.201113639040295e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.674522836179109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 6.191022087388929e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 6.754533481152732e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 7.369336097338176e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 8.040098500816591e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 8.771914192675035e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 9.570340288223895e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.0441439715505289e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.1391827254740616e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.2428719768322753e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.3559991002779127e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.4794231378849795e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.6140813223702474e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.760996194063197e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.9212833656678184e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.0961599937787193e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.286954021480908e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.4951142622178246e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.722221401500423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.97e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 4.95e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.4005526486188417e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.892114931414935e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 6.428419575519102e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 7.013539063636937e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 7.651916558851751e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 8.348399644225699e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 9.108277133404364e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 9.937319231749773e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.0841821352969109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.1828651923965584e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.2905304540921733e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.407995487266821e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.5361522743438803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.6759739866443808e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.8285223742603212e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.9949558285596752e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.1765381785465717e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.3746482878726702e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.59079052537554e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.826606188653227e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 3.0838859674209225e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 3.364583541291625e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 3.670830415236737e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 4.004952105381278e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 4.3694857980421155e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 4.7671996161048006e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.201113639040295e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.674522836179109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 6.191022087388929e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 6.754533481152732e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 7.369336097338176e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 8.040098500816591e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 8.771914192675035e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 9.570340288223895e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.0441439715505289e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.1391827254740616e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.2428719768322753e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.3559991002779127e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.4794231378849795e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.6140813223702474e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.760996194063197e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.9212833656678184e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.0961599937787193e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.286954021480908e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.4951142622178246e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.722221401500423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.97e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 4.95e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.4005526486188417e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.892114931414935e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 6.428419575519102e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 7.013539063636937e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 7.651916558851751e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 8.348399644225699e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 9.108277133404364e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 9.937319231749773e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.0841821352969109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.1828651923965584e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.2905304540921733e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.407995487266821e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.5361522743438803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.6759739866443808e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.8285223742603212e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.9949558285596752e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.1765381785465717e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.3746482878726702e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.59079052537554e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.826606188653227e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 3.0838859674209225e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 3.364583541291625e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 3.670830415236737e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 4.004952105381278e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 4.3694857980421155e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 4.7671996161048006e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.201113639040295e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.674522836179109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 6.191022087388929e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 6.754533481152732e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 7.369336097338176e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 8.040098500816591e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 8.771914192675035e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 9.570340288223895e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.0441439715505289e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.1391827254740616e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.2428719768322753e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.3559991002779127e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.4794231378849795e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.6140813223702474e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.760996194063197e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.9212833656678184e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.0961599937787193e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.286954021480908e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.4951142622178246e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.722221401500423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.97e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 4.95e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.4005526486188417e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.892114931414935e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 6.428419575519102e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 7.013539063636937e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 7.651916558851751e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 8.348399644225699e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 9.108277133404364e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 9.937319231749773e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.0841821352969109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.1828651923965584e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.2905304540921733e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.407995487266821e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.5361522743438803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.6759739866443808e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.8285223742603212e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.9949558285596752e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.1765381785465717e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.3746482878726702e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.59079052537554e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.826606188653227e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 3.0838859674209225e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 3.364583541291625e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 3.670830415236737e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 4.004952105381278e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 4.3694857980421155e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 4.7671996161048006e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.201113639040295e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.674522836179109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 6.191022087388929e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 6.754533481152732e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 7.369336097338176e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 8.040098500816591e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 8.771914192675035e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 9.570340288223895e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.0441439715505289e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.1391827254740616e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.2428719768322753e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.3559991002779127e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.4794231378849795e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.6140813223702474e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.760996194063197e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.9212833656678184e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.0961599937787193e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.286954021480908e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.4951142622178246e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.722221401500423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.97e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 4.95e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.4005526486188417e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.892114931414935e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 6.428419575519102e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 7.013539063636937e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 7.651916558851751e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 8.348399644225699e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 9.108277133404364e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 9.937319231749773e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.0841821352969109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.1828651923965584e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.2905304540921733e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.407995487266821e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.5361522743438803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.6759739866443808e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.8285223742603212e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.9949558285596752e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.1765381785465717e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.3746482878726702e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.59079052537554e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.826606188653227e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 3.0838859674209225e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 3.364583541291625e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 3.670830415236737e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 4.004952105381278e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 4.3694857980421155e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 4.7671996161048006e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.201113639040295e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.674522836179109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 6.191022087388929e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 6.754533481152732e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 7.369336097338176e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 8.040098500816591e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 8.771914192675035e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 9.570340288223895e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.0441439715505289e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.1391827254740616e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.2428719768322753e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.3559991002779127e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.4794231378849795e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.6140813223702474e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.760996194063197e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.9212833656678184e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.0961599937787193e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.286954021480908e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.4951142622178246e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.722221401500423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.97e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 4.95e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.4005526486188417e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.892114931414935e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 6.428419575519102e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 7.013539063636937e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 7.651916558851751e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 8.348399644225699e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 9.108277133404364e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 9.937319231749773e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.0841821352969109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.1828651923965584e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.2905304540921733e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.407995487266821e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.5361522743438803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.6759739866443808e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.8285223742603212e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.9949558285596752e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.1765381785465717e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.3746482878726702e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.59079052537554e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.826606188653227e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 3.0838859674209225e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 3.364583541291625e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 3.670830415236737e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 4.004952105381278e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 4.3694857980421155e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 4.7671996161048006e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.201113639040295e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.674522836179109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 6.191022087388929e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 6.754533481152732e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 7.369336097338176e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 8.040098500816591e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 8.771914192675035e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 9.570340288223895e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.0441439715505289e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.1391827254740616e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.2428719768322753e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.3559991002779127e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.4794231378849795e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.6140813223702474e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.760996194063197e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.9212833656678184e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.0961599937787193e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.286954021480908e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.4951142622178246e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.722221401500423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.97e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 4.95e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.4005526486188417e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.892114931414935e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 6.428419575519102e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 7.013539063636937e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 7.651916558851751e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 8.348399644225699e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 9.108277133404364e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 9.937319231749773e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.0841821352969109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.1828651923965584e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.2905304540921733e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.407995487266821e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.5361522743438803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.6759739866443808e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.8285223742603212e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.9949558285596752e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.1765381785465717e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.3746482878726702e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.59079052537554e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.826606188653227e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 3.0838859674209225e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 3.364583541291625e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 3.670830415236737e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 4.004952105381278e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 4.3694857980421155e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 4.7671996161048006e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.201113639040295e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.674522836179109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 6.191022087388929e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 6.754533481152732e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 7.369336097338176e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 8.040098500816591e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 8.771914192675035e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 9.570340288223895e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.0441439715505289e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.1391827254740616e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.2428719768322753e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.3559991002779127e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.4794231378849795e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.6140813223702474e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.760996194063197e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.9212833656678184e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.0961599937787193e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.286954021480908e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.4951142622178246e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.722221401500423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.97e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 4.95e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.4005526486188417e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.892114931414935e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 6.428419575519102e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 7.013539063636937e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 7.651916558851751e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 8.348399644225699e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 9.108277133404364e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 9.937319231749773e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.0841821352969109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.1828651923965584e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.2905304540921733e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.407995487266821e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.5361522743438803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.6759739866443808e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.8285223742603212e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.9949558285596752e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.1765381785465717e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.3746482878726702e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.59079052537554e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.826606188653227e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 3.0838859674209225e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 3.364583541291625e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 3.670830415236737e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 4.004952105381278e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 4.3694857980421155e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 4.7671996161048006e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.201113639040295e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.674522836179109e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 6.191022087388929e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 6.754533481152732e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 7.369336097338176e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 8.040098500816591e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 8.771914192675035e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 9.570340288223895e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.0441439715505289e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.1391827254740616e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.2428719768322753e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.3559991002779127e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.4794231378849795e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.6140813223702474e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.760996194063197e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.9212833656678184e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.0961599937787193e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.286954021480908e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.4951142622178246e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.722221401500423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.97e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.0499999999999996e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.509654722328313e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 6.011147556292005e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 6.558286637650801e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 7.155226721488188e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 7.806500731757848e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 8.517054182492885e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 9.292282732058999e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.0138073155623505e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.1060848046968485e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.2067614589096202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.3166017763970655e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.4364398405449385e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.5671856536235545e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.7098320469806308e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.8654622202049742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.035257966510376e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.2205086468000378e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.4226209805569664e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.643129727908379e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.883709343979555e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 3.146186694035487e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 3.4325549259641837e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 3.7449886054435405e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 4.085860228722314e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 4.457758238406603e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 4.863506679056413e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.306186641849189e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.789159661152425e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 6.316093240669512e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 6.890988702994202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 7.518211574052078e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 8.202524733156321e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 8.949124580405845e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 9.763680496066803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.0652377891576101e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.162196517907881e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.2679805016167658e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.3833930214956483e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.509310474003868e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.6466890258524747e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.7965718747513423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.960097171034845e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.1385066603197032e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.3331551128239566e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.5455206109494977e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.777215773247906e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 3.0300000000000002e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.0499999999999996e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.509654722328313e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 6.011147556292005e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 6.558286637650801e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 7.155226721488188e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 7.806500731757848e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 8.517054182492885e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 9.292282732058999e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.0138073155623505e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.1060848046968485e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.2067614589096202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.3166017763970655e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.4364398405449385e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.5671856536235545e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.7098320469806308e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.8654622202049742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.035257966510376e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.2205086468000378e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.4226209805569664e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.643129727908379e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.883709343979555e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 3.146186694035487e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 3.4325549259641837e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 3.7449886054435405e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 4.085860228722314e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 4.457758238406603e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 4.863506679056413e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.306186641849189e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.789159661152425e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 6.316093240669512e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 6.890988702994202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 7.518211574052078e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 8.202524733156321e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 8.949124580405845e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 9.763680496066803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.0652377891576101e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.162196517907881e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.2679805016167658e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.3833930214956483e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.509310474003868e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.6466890258524747e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.7965718747513423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.960097171034845e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.1385066603197032e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.3331551128239566e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.5455206109494977e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.777215773247906e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 3.0300000000000002e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.0499999999999996e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.509654722328313e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 6.011147556292005e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 6.558286637650801e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 7.155226721488188e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 7.806500731757848e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 8.517054182492885e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 9.292282732058999e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.0138073155623505e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.1060848046968485e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.2067614589096202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.3166017763970655e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.4364398405449385e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.5671856536235545e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.7098320469806308e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.8654622202049742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.035257966510376e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.2205086468000378e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.4226209805569664e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.643129727908379e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.883709343979555e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 3.146186694035487e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 3.4325549259641837e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 3.7449886054435405e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 4.085860228722314e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 4.457758238406603e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 4.863506679056413e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.306186641849189e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.789159661152425e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 6.316093240669512e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 6.890988702994202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 7.518211574052078e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 8.202524733156321e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 8.949124580405845e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 9.763680496066803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.0652377891576101e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.162196517907881e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.2679805016167658e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.3833930214956483e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.509310474003868e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.6466890258524747e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.7965718747513423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.960097171034845e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.1385066603197032e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.3331551128239566e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.5455206109494977e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.777215773247906e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 3.0300000000000002e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.0499999999999996e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.509654722328313e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 6.011147556292005e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 6.558286637650801e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 7.155226721488188e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 7.806500731757848e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 8.517054182492885e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 9.292282732058999e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.0138073155623505e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.1060848046968485e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.2067614589096202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.3166017763970655e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.4364398405449385e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.5671856536235545e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.7098320469806308e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.8654622202049742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.035257966510376e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.2205086468000378e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.4226209805569664e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.643129727908379e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.883709343979555e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 3.146186694035487e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 3.4325549259641837e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 3.7449886054435405e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 4.085860228722314e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 4.457758238406603e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 4.863506679056413e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.306186641849189e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.789159661152425e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 6.316093240669512e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 6.890988702994202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 7.518211574052078e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 8.202524733156321e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 8.949124580405845e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 9.763680496066803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.0652377891576101e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.162196517907881e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.2679805016167658e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.3833930214956483e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.509310474003868e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.6466890258524747e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.7965718747513423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.960097171034845e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.1385066603197032e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.3331551128239566e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.5455206109494977e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.777215773247906e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 3.0300000000000002e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.0499999999999996e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.509654722328313e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 6.011147556292005e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 6.558286637650801e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 7.155226721488188e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 7.806500731757848e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 8.517054182492885e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 9.292282732058999e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.0138073155623505e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.1060848046968485e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.2067614589096202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.3166017763970655e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.4364398405449385e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.5671856536235545e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.7098320469806308e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.8654622202049742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.035257966510376e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.2205086468000378e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.4226209805569664e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.643129727908379e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.883709343979555e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 3.146186694035487e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 3.4325549259641837e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 3.7449886054435405e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 4.085860228722314e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 4.457758238406603e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 4.863506679056413e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.306186641849189e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.789159661152425e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 6.316093240669512e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 6.890988702994202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 7.518211574052078e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 8.202524733156321e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 8.949124580405845e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 9.763680496066803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.0652377891576101e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.162196517907881e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.2679805016167658e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.3833930214956483e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.509310474003868e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.6466890258524747e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.7965718747513423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.960097171034845e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.1385066603197032e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.3331551128239566e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.5455206109494977e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.777215773247906e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 3.0300000000000002e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.0499999999999996e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.509654722328313e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 6.011147556292005e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 6.558286637650801e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 7.155226721488188e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 7.806500731757848e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 8.517054182492885e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 9.292282732058999e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.0138073155623505e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.1060848046968485e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.2067614589096202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.3166017763970655e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.4364398405449385e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.5671856536235545e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.7098320469806308e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.8654622202049742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.035257966510376e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.2205086468000378e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.4226209805569664e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.643129727908379e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.883709343979555e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 3.146186694035487e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 3.4325549259641837e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 3.7449886054435405e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 4.085860228722314e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 4.457758238406603e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 4.863506679056413e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.306186641849189e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.789159661152425e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 6.316093240669512e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 6.890988702994202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 7.518211574052078e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 8.202524733156321e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 8.949124580405845e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 9.763680496066803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.0652377891576101e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.162196517907881e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.2679805016167658e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.3833930214956483e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.509310474003868e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.6466890258524747e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.7965718747513423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.960097171034845e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.1385066603197032e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.3331551128239566e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.5455206109494977e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.777215773247906e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 3.0300000000000002e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.0499999999999996e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.509654722328313e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 6.011147556292005e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 6.558286637650801e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 7.155226721488188e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 7.806500731757848e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 8.517054182492885e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 9.292282732058999e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.0138073155623505e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.1060848046968485e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.2067614589096202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.3166017763970655e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.4364398405449385e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.5671856536235545e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.7098320469806308e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.8654622202049742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.035257966510376e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.2205086468000378e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.4226209805569664e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.643129727908379e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.883709343979555e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 3.146186694035487e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 3.4325549259641837e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 3.7449886054435405e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 4.085860228722314e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 4.457758238406603e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 4.863506679056413e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.306186641849189e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.789159661152425e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 6.316093240669512e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 6.890988702994202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 7.518211574052078e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 8.202524733156321e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 8.949124580405845e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 9.763680496066803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.0652377891576101e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.162196517907881e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.2679805016167658e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.3833930214956483e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.509310474003868e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.6466890258524747e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.7965718747513423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.960097171034845e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.1385066603197032e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.3331551128239566e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.5455206109494977e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.777215773247906e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 3.0300000000000002e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.0499999999999996e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.509654722328313e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 6.011147556292005e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 6.558286637650801e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 7.155226721488188e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 7.806500731757848e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 8.517054182492885e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 9.292282732058999e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.0138073155623505e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.1060848046968485e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.2067614589096202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.3166017763970655e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.4364398405449385e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.5671856536235545e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.7098320469806308e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.8654622202049742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.035257966510376e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.2205086468000378e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.4226209805569664e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.643129727908379e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.883709343979555e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 3.146186694035487e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 3.4325549259641837e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 3.7449886054435405e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 4.085860228722314e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 4.457758238406603e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 4.863506679056413e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.306186641849189e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.789159661152425e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 6.316093240669512e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 6.890988702994202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 7.518211574052078e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 8.202524733156321e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 8.949124580405845e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 9.763680496066803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.0652377891576101e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.162196517907881e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.2679805016167658e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.3833930214956483e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.509310474003868e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.6466890258524747e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.7965718747513423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.960097171034845e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.1385066603197032e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.3331551128239566e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.5455206109494977e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.777215773247906e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 3.0300000000000002e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.0499999999999996e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.509654722328313e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 6.011147556292005e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 6.558286637650801e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 7.155226721488188e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 7.806500731757848e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 8.517054182492885e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 9.292282732058999e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.0138073155623505e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.1060848046968485e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.2067614589096202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.3166017763970655e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.4364398405449385e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.5671856536235545e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.7098320469806308e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.8654622202049742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.035257966510376e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.2205086468000378e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.4226209805569664e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.643129727908379e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.883709343979555e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 3.146186694035487e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 3.4325549259641837e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 3.7449886054435405e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 4.085860228722314e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 4.457758238406603e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 4.863506679056413e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.306186641849189e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.789159661152425e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 6.316093240669512e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 6.890988702994202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 7.518211574052078e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 8.202524733156321e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 8.949124580405845e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 9.763680496066803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.0652377891576101e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.162196517907881e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.2679805016167658e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.3833930214956483e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.509310474003868e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.6466890258524747e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.7965718747513423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.960097171034845e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.1385066603197032e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.3331551128239566e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.5455206109494977e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.777215773247906e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 3.0300000000000002e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.0499999999999996e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.509654722328313e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 6.011147556292005e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 6.558286637650801e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 7.155226721488188e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 7.806500731757848e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 8.517054182492885e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 9.292282732058999e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.0138073155623505e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.1060848046968485e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.2067614589096202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.3166017763970655e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.4364398405449385e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.5671856536235545e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.7098320469806308e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.8654622202049742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.035257966510376e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.2205086468000378e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.4226209805569664e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.643129727908379e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.883709343979555e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 3.146186694035487e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 3.4325549259641837e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 3.7449886054435405e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 4.085860228722314e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 4.457758238406603e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 4.863506679056413e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.306186641849189e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.789159661152425e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 6.316093240669512e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 6.890988702994202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 7.518211574052078e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 8.202524733156321e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 8.949124580405845e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 9.763680496066803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.0652377891576101e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.162196517907881e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.2679805016167658e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.3833930214956483e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.509310474003868e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.6466890258524747e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.7965718747513423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.960097171034845e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.1385066603197032e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.3331551128239566e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.5455206109494977e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.777215773247906e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 3.0300000000000002e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.0499999999999996e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.509654722328313e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 6.011147556292005e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 6.558286637650801e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 7.155226721488188e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 7.806500731757848e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 8.517054182492885e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 9.292282732058999e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.0138073155623505e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.1060848046968485e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.2067614589096202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.3166017763970655e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.4364398405449385e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.5671856536235545e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.7098320469806308e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.8654622202049742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.035257966510376e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.2205086468000378e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.4226209805569664e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.643129727908379e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.883709343979555e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 3.146186694035487e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 3.4325549259641837e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 3.7449886054435405e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 4.085860228722314e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 4.457758238406603e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 4.863506679056413e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.306186641849189e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.789159661152425e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 6.316093240669512e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 6.890988702994202e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 7.518211574052078e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 8.202524733156321e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 8.949124580405845e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 9.763680496066803e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.0652377891576101e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.162196517907881e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.2679805016167658e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.3833930214956483e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.509310474003868e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.6466890258524747e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.7965718747513423e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.960097171034845e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.1385066603197032e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.3331551128239566e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.5455206109494977e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.777215773247906e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 3.0300000000000002e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.0e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 3.0e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.0e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 3
  horn.drive.amplitude: 3.0e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.0e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 4
  horn.drive.amplitude: 3.0e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.0e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 5
  horn.drive.amplitude: 3.0e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.0e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 6
  horn.drive.amplitude: 3.0e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.0e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 7
  horn.drive.amplitude: 3.0e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.0e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 8
  horn.drive.amplitude: 3.0e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.0e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 9
  horn.drive.amplitude: 3.0e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.0e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 10
  horn.drive.amplitude: 3.0e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.0e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 11
  horn.drive.amplitude: 3.0e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.0e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 12
  horn.drive.amplitude: 3.0e-06
  solver.dt: 5.0e-10
  output.every: 20
  solver.damping_velocity: predicted
- chain.spheres: 2
  horn.drive.amplitude: 5.0e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 2
  horn.drive.amplitude: 3.0e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 5.0e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 3
  horn.drive.amplitude: 3.0e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 5.0e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 4
  horn.drive.amplitude: 3.0e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 5.0e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 5
  horn.drive.amplitude: 3.0e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 5.0e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 6
  horn.drive.amplitude: 3.0e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 5.0e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 7
  horn.drive.amplitude: 3.0e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 5.0e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 8
  horn.drive.amplitude: 3.0e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 5.0e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 9
  horn.drive.amplitude: 3.0e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 5.0e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 10
  horn.drive.amplitude: 3.0e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 5.0e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 11
  horn.drive.amplitude: 3.0e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 5.0e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 5.4551036854735774e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 5.95163124385347e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 6.493353106584952e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 7.084382892562562e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 7.7292086453048e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 8.432726913359292e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 9.200279932731682e-08
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.0037696193686639e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.0951334699968797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.1948133256530894e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.3035661152446194e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.4222176639058797e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.5516689639837174e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.6929030168125058e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.8469922972326477e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 2.0151068975350256e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 2.1985234126733048e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 2.3986346342148184e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 2.6169601266419597e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 2.855157766316391e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 3.115036330728205e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 3.3985692336279044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 3.707909510340139e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 4.045406167051796e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 4.413622018224359e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 4.815353147580607e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 5.253650140444742e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 5.731841248665767e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 6.253557664029221e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 6.822761092073467e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 7.443773835695127e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 8.121311616986456e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 8.86051938654044e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 9.667010392145349e-07
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.0546908803540695e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.1506896216909714e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.2554262392245206e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.3696960608867805e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.4943668059444237e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.630385174111361e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.7787840344072697e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 1.9406902683513317e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 2.1173333270492113e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 2.3100545671524322e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 2.520317436583661e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 2.7497185873741644e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
- chain.spheres: 12
  horn.drive.amplitude: 3.0e-06
  solver.dt: 1.0e-09
  output.every: 10
  solver.damping_velocity: half_step
batch: 12
set:
  effects:
  - contact_damping
  - precompression
  - horn_resonance
  - plasticity
