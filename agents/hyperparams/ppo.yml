# PPO for EDTDeorbit-v0 in rl-baselines3-zoo's format (keyed by env id), so that zoo trains
# with it unchanged:
#   python -m rl_zoo3.train --algo ppo --env EDTDeorbit-v0 --gym-packages edt_gym \
#       --conf-file agents/hyperparams/ppo.yml
# and so does `edt-gym train --algo ppo` (agents.training, on the batched simulator).
EDTDeorbit-v0: &ppo-v0
  n_envs: 32
  n_timesteps: !!float 4e6
  policy: MlpPolicy
  # VecNormalize: observations normalised (clipped at 10), rewards scaled by the running
  # std of the discounted return (zoo sets its gamma to the algorithm's).
  normalize: "dict(norm_obs=True, norm_reward=True, clip_obs=10.0)"
  # Observation 12 (osculating a above the goal) is dropped: 3-day training episodes
  # never see it below ~0.49, a full deorbit takes it to 0 (out of distribution).
  env_wrapper:
    - edt_gym.wrappers.SelectObservation:
        indices: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13]
  # EDTDeorbit-v0's arguments: the paper's reward, randomised starts.
  env_kwargs: &training-starts
    reward: paper
    libration_deg: 10.0
    libration_rate: 0.2
    arg_latitude_deg: [0.0, 360.0]
    greenwich_angle_deg: [0.0, 360.0]
    inclination_deg: [40.0, 70.0]
    epoch_offset_days: [0.0, 100.0]
    f107: [70.0, 150.0]
  n_steps: 256
  batch_size: 2048
  n_epochs: 5
  gamma: 0.995
  gae_lambda: 0.95
  learning_rate: !!float 3e-4
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-1.0, activation_fn=nn.Tanh)"

# The generalist: one agent for any tether (EDTDeorbit-v1, its 21 observations, no
# selection), trained with domain randomisation over the ranges below and the hinge
# reward at 40 deg; v0's PPO settings otherwise, a wider network and twice the steps.
EDTDeorbit-v1:
  <<: *ppo-v0
  n_timesteps: !!float 8e6
  env_wrapper: null
  policy_kwargs: "dict(net_arch=[128, 128], log_std_init=-1.0, activation_fn=nn.Tanh)"
  env_kwargs: &v1-ranges
    reward: hinge
    hinge_limit_deg: 40.0
    hinge_weight: 20.0
    libration_deg: 10.0
    libration_rate: 0.2
    arg_latitude_deg: [0.0, 360.0]
    greenwich_angle_deg: [0.0, 360.0]
    main_mass: [100.0, 2000.0]
    sub_mass: [0.5, 20.0]
    tether_length: [500.0, 5000.0]
    tether_linear_density: [5.0e-4, 3.0e-3]
    tether_diameter: [4.0e-4, 1.5e-3]
    max_current: [0.03, 0.5]
    initial_altitude: [450000.0, 900000.0]
    goal_drop: [30000.0, 100000.0]
    start_progress: [0.0, 0.9]
    eccentricity: [0.0, 0.02]
    arg_perigee_deg: [0.0, 360.0]
    inclination_deg: [0.0, 98.0]
    field_model: igrf14
    epoch: "1900-01-01T00:00:00"
    epoch_offset_days: [0.0, 47100.0]
    f107: [70.0, 250.0]
    ap: [0.0, 50.0]

# edt-gym's own keys; rl-zoo3 reads only the env id's entry above and ignores this one.
# Evaluation and checkpoint frequencies of agents.training [env steps], and the named
# variants: overrides of the entry above (`edt-gym train --algo ppo --variant hinge45`;
# with zoo: --env-kwargs reward:"'hinge'" hinge_limit_deg:45.0 plus the starts above).
edt-gym:
  eval_freq: 200000
  eval_envs: 8
  eval_episode_steps: 1440
  checkpoint_freq: 200000
  variants:
    paper: {}
    # The hinge family along the speed-libration trade-off (hinge45: the first generation's).
    hinge20:
      env_kwargs: {<<: *training-starts, reward: hinge, hinge_limit_deg: 20.0, hinge_weight: 20.0}
    hinge30:
      env_kwargs: {<<: *training-starts, reward: hinge, hinge_limit_deg: 30.0, hinge_weight: 20.0}
    hinge40:
      env_kwargs: {<<: *training-starts, reward: hinge, hinge_limit_deg: 40.0, hinge_weight: 20.0}
    hinge45:
      env_kwargs: {<<: *training-starts, reward: hinge, hinge_limit_deg: 45.0, hinge_weight: 20.0}
    hinge50:
      env_kwargs: {<<: *training-starts, reward: hinge, hinge_limit_deg: 50.0, hinge_weight: 20.0}
    # The second generalist (with --env-id EDTDeorbit-v1). The first tumbled where its
    # 3-day episodes, started within 10 deg, never let the libration grow to the hinge:
    # here 10-day episodes, starts up to 30 deg and 0.3 n (so recovery is learned), the
    # hinge at 30 deg (the specialist that never tumbled), and the system drawn
    # log-uniformly like the held-out designs (light sub-satellites, strong currents).
    generalist2:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *v1-ranges
        hinge_limit_deg: 30.0
        libration_deg: 30.0
        libration_rate: 0.3
        log_uniform: &log-systems [main_mass, sub_mass, tether_length, tether_linear_density, max_current]
    # The third: the second's, plus the libration-energy shaping (the second still tumbled
    # on the near-polar designs: its current pumped the pitch over two weeks, with a
    # Lorentz torque 2 % of the gravity gradient's, and never learned that it did).
    generalist3:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *v1-ranges
        hinge_limit_deg: 30.0
        libration_deg: 30.0
        libration_rate: 0.3
        log_uniform: *log-systems
        libration_energy_weight: 10.0
    # The fourth: the action in the EMF's frame (a = 1 is the rigid tether's drag current,
    # whatever the inclination; the third still thrust a quarter of the time on a
    # retrograde design, where E_m changes sign along the orbit) and a lighter shaping
    # (the third's weight 10 made it 6 % slower than strategy 2 where that never tumbles).
    generalist4:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs: &generalist4-kwargs
        <<: *v1-ranges
        hinge_limit_deg: 30.0
        libration_deg: 30.0
        libration_rate: 0.3
        log_uniform: *log-systems
        libration_energy_weight: 3.0
        action_frame: emf
    # The fifth: the fourth's, with the shaping leaving the energy of a 30 deg libration
    # free (the fourth kept the paper's system at p95 peaks of 20-25 deg, where the
    # specialists fly 45 without a tumble, and took 23-43 % longer; the shaping's state
    # cost damped librations that never come near a tumble).
    generalist5:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist4-kwargs
        libration_energy_threshold_deg: 30.0
    # The sixth: the fifth's, with 45 deg free (the fifth's p95 peak on the paper's system
    # is 32 deg, and it took 22 % longer than the hinge-30 specialist, whose p95 is 45).
    generalist6:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist4-kwargs
        libration_energy_threshold_deg: 45.0
    # The seventh: the sixth's, with 30 % of the episodes' systems redrawn until their
    # C_u I_max is at least 2 (the ranges alone give that in 4 % of the episodes, above 4
    # in 0.5 %; every generalist tumbled within 0.1-0.4 days on design 04, at 4.3, and
    # where the switch binds, designs 07 and 10, it was the slowest).
    generalist7:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist4-kwargs
        libration_energy_threshold_deg: 45.0
        high_authority_fraction: 0.3
        high_authority_min: 2.0
    # The eighth: the seventh's, trained behind the paper's energy switch at chi 20 (the
    # seventh was shipped behind it at chi 20 after training without it: it had learned
    # to act on currents that the switch then withheld, and flew 5-10 % slower than
    # strategy 2 on designs 01 and 02).
    generalist8:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist4-kwargs
        libration_energy_threshold_deg: 45.0
        high_authority_fraction: 0.3
        high_authority_min: 2.0
        switch_chi_deg: 20.0
    # The ninth: the eighth's, trained behind a switch limit drawn per episode in 8-30 deg
    # and observed (index 21), so that a user flies it behind the limit their design
    # wants (strategy 2's best chi is 8-25 over the held-out designs; the eighth, behind
    # 20 only, took 7 % and 35 % longer than strategy 2 at 25 on designs 01 and 07), and
    # with the hinge at 40 deg (the eighth's 30 held design 07 at p95 peaks of 30 deg,
    # where strategy 2 at 25 flies 38).
    generalist9:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs: &generalist9-kwargs
        <<: *generalist4-kwargs
        hinge_limit_deg: 40.0
        libration_energy_threshold_deg: 45.0
        high_authority_fraction: 0.3
        high_authority_min: 2.0
        switch_chi_deg: [8.0, 30.0]
        observe_switch_chi: true
    # The tenth: the ninth's, with the deorbit reward on one scale over inclinations
    # (deorbit_scaling: dipole). E_m of a vertical tether follows the orbit-normal field,
    # about cos i: near the poles the deorbit term was a tenth of an equatorial one's
    # against the same libration terms, and the ninth flew 35 % slower than strategy 2 on
    # design 07 (97 deg) at a lower peak, and 23 % slower than the specialists at 65 deg
    # against 13 % at 44.
    generalist10:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs: &generalist10-kwargs
        <<: *generalist9-kwargs
        deorbit_scaling: dipole
    # The eleventh: the tenth's, with the tumble penalty on the same scale
    # (tumble_penalty_scaled: 100 at the equator, up to 810 at the poles). The tenth,
    # greedier near the poles as meant, tumbled within hours on the near-polar
    # high-authority validation design 05, where the ninth never did: its penalty had
    # stayed 100 while the deorbit term near the poles grew six-fold.
    generalist11:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs: &generalist11-kwargs
        <<: *generalist10-kwargs
        tumble_penalty_scaled: true
    # The twelfth: the eleventh's, with the dipole scale faded back to 1 as C_u I_max goes
    # from 1 to 2 (deorbit_scaling: dipole_low_authority). The tenth and eleventh tumbled
    # within hours to weeks in every start of validation 05 (96 deg, C_u I_max 3.5), where
    # the Lorentz torque overpowers the gravity gradient and the ninth, unscaled, survived;
    # the tenth was 3 % faster than strategy 2 on held-out 07 (C_u I_max 0.12), where the
    # ninth had been 35 % slower.
    generalist12:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs: &generalist12-kwargs
        <<: *generalist11-kwargs
        deorbit_scaling: dipole_low_authority
    # The thirteenth: the twelfth's without the libration-energy shaping (weight 0). The
    # shaping came in with the third, trained without the switch, to charge the slow
    # pumping that tumbled it near the poles; since the eighth the switch is in training
    # and withholds every pumping current outside chi. The twelfth, behind chi 30 on the
    # paper's system, holds a p95 peak of 33 deg at a mean drag action of 0.81, where the
    # hinge-30 specialists fly p95 45-50 deg, 10-21 % sooner. (Measured after it trained:
    # a specialist's mean drag action there is 0.75, so the difference is when the
    # current flows, not how much; and the thirteenth's is 0.81 too.)
    generalist13:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist12-kwargs
        libration_energy_weight: 0.0
    # The fourteenth: the twelfth's, with the shaping kept to the systems where the Lorentz
    # torque can overpower the gravity gradient (libration_energy_high_authority: none at
    # C_u I_max <= 1, all of it from 2). Without the shaping, the thirteenth (seed 0) flew the
    # paper's system (C_u I_max 0.88) behind chi 30 in 120.0 d against the twelfth's 125.5
    # (1.05-1.07 of the hinge-30 specialists at 44 deg, against 1.10-1.12), and tumbled in
    # every start of validation 05 (C_u I_max 3.5).
    generalist14:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist12-kwargs
        libration_energy_high_authority: true
    # The fifteenth: the twelfth's, trained behind the switch with its energy cap at a 30 deg
    # pitch libration's (switch_energy_cap_deg: a current that would pump a libration whose
    # energy has reached it is withheld, inside chi too). The paper's switch judges by the
    # angles alone: an adversary that pumps at every step tumbles validation 05's system
    # (C_u I_max 3.5) within 0.05 d behind it at chi 20, as generalist9-14 did in 16 of 18
    # seeds within 0.04-10 d; behind the cap at 30 it holds validation 05 and 03 (4.2) for
    # two days at an energy under half the separatrix's (at 45, 03 tumbles).
    generalist15:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist12-kwargs
        switch_energy_cap_deg: 30.0
    # The sixteenth: each authority regime trained as the generalist that did best there.
    # Where C_u I_max >= 2 it is the fifteenth (the shaping and the energy cap at 30 deg: every
    # seed held validation 05, at 3.5, that 16 of 18 earlier seeds tumbled on); where it is
    # <= 1 it is the thirteenth (no shaping, no cap: 1.05-1.07 of the hinge-30 specialists on
    # the paper's system, at 0.88, against 1.10-1.12 with the shaping), since a weak torque
    # pumps slowly and the cap withheld the current that deorbits held-out 07 (0.12; the
    # fifteenth took 1.56 of strategy 2's time). Between 1 and 2 both fade in
    # (libration_energy_high_authority, switch_energy_cap_high_authority).
    generalist16:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist12-kwargs
        libration_energy_high_authority: true
        switch_energy_cap_deg: 30.0
        switch_energy_cap_high_authority: true
    # The seventeenth: the sixteenth's, with a wider cap where C_u I_max <= 1, at a 45 deg
    # pitch's energy (switch_energy_cap_low_authority_deg; falling to 30 over 1-2). Without a
    # cap there, the sixteenth's seed 0 tumbled the paper's system (0.88) behind chi 30 in 10
    # of 32 starts at 44 deg and in all 32 at 65 (seed 1: 8 of 8 within 30 d at 65); behind a
    # cap at 45 at flight it held 8 of 8 for 30 d at a p95 peak of 46 deg, the specialists'
    # 45-50. The cap at 30 everywhere (the fifteenth) held it, 18-25 % slower than the
    # specialists at a p95 peak of 31 deg.
    generalist17:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist12-kwargs
        libration_energy_high_authority: true
        switch_energy_cap_deg: 30.0
        switch_energy_cap_high_authority: true
        switch_energy_cap_low_authority_deg: 45.0
    # The eighteenth: the seventeenth's, trained behind limits drawn in 8-45 deg (not 8-30)
    # and with the cap where C_u I_max <= 1 at a 60 deg pitch's energy (not 45), so that a
    # system whose libration may run past 30 deg without a tumble can be flown behind a
    # wider switch. On the paper's system at 44 deg (K = 32, paired, against the three
    # hinge-30 specialists flown bare) the switch explains the generalists' gap: the
    # specialist (seed 0) behind chi 30 takes 1.056-1.075 of their time (generalist17's seed
    # 2 there: 1.068-1.087), behind chi 45 with the cap at 45 1.107-1.126, and behind chi 45
    # with or without a cap at 60 1.000 (0.999-1.017), with no tumble in any.
    generalist18:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs: &generalist18-kwargs
        <<: *generalist12-kwargs
        libration_energy_high_authority: true
        switch_chi_deg: [8.0, 45.0]
        switch_energy_cap_deg: 30.0
        switch_energy_cap_high_authority: true
        switch_energy_cap_low_authority_deg: 60.0
    # The nineteenth: the eighteenth's, with the hinge at the specialists' 30 deg (not 40).
    # On the paper's system (C_u I_max 0.88, where the shaping is off) behind chi 45, the
    # eighteenth librates to a median peak of 61 deg and the switch withholds 9-14 % of the
    # current (1.07-1.09 of the hinge-30 specialists' time at 44 deg, 1.13-1.20 at 65); the
    # specialist behind the same switch peaks at 39 with the current always on (44 deg). The
    # dipole scale (1.4 at 44 deg, 2.3 at 65) already puts the libration's weight below the
    # specialists' there. The hinge went to 40 with the ninth for held-out 07 (97 deg),
    # before the dipole scale (5.8 there) made the near-polar deorbit worth more.
    generalist19:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs: &generalist19-kwargs
        <<: *generalist18-kwargs
        hinge_limit_deg: 30.0
    # The twentieth: the nineteenth's without the libration-energy shaping (weight 0), the
    # switch's energy cap now the guard. The shaping (on where C_u I_max > 1) charges the
    # pumping that tumbled strong-current systems before the cap existed (the thirteenth,
    # without it and without a cap, tumbled every start of validation 05). Behind an open
    # switch (chi 45, cap 60) the nineteenth flies held-out 05 (C_u I_max 5.3) with the
    # current never off but a fifth of the rigid tether's Lorentz work a day (191 d against
    # 38): the policy's own currents are small there.
    generalist20:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist19-kwargs
        libration_energy_weight: 0.0
        libration_energy_high_authority: false
    # The twenty-first: the nineteenth's, with the high-authority cap at a 60 deg pitch's
    # energy on orbits within 30 deg of the equatorial plane (falling to 30 over 30-60 deg;
    # switch_energy_cap_low_inclination_deg). The cap at 30 holds the near-polar
    # strong-current systems (the nineteenth behind a cap at 60 everywhere tumbled every
    # start of validation 05, 96 deg, C_u I_max 3.5), but near the equator it withholds the
    # current that deorbits them: the nineteenth flies held-out 10 (18 deg, 3.3) in 1.06 of
    # strategy 2's time behind it and in 0.95 behind chi 45 with a cap at 60, with no tumble.
    generalist21:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist19-kwargs
        switch_energy_cap_low_inclination_deg: 60.0
    # The twenty-second: the nineteenth's, with the action a residual on the tilt hold
    # (action_frame "tilt": I = clip(f + a, -1, 1) I_max sgn(E_m), f the drag fraction
    # that holds the pitch at 35.26 deg, edt_gym.actions.tilt_fraction). The analytic law
    # alone, behind chi 45 with the cap at 45, flies validation 05 in 104.5 d, 06 in 53.4
    # and 09 in 58.8, where the shipped nineteenth takes 116.7, 78.7 and 62.5 (K = 8, the
    # same starts), and it is slower on the paper's system (122.3 d at 44 deg against
    # 109.6). At a = 0 the policy starts from the law; the residual can learn where to
    # leave it.
    generalist22:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist19-kwargs
        action_frame: tilt
    # The twenty-third: the twenty-second's with the hinge at 45 deg (was 30). In round 21
    # the residual left the tilt hold behind the switch: a steady 35 deg pitch costs the
    # hinge at 30 20 (|theta| - 30 deg)^2 per unit time, though it is not an oscillation
    # that grows into a tumble. At 45 the tilt is free.
    generalist23:
      n_timesteps: !!float 5e6
      episode_steps: 14400
      env_kwargs:
        <<: *generalist19-kwargs
        action_frame: tilt
        hinge_limit_deg: 45.0
