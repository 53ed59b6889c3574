// The browser campaign's file, without the DOM: the factors a user can pick for the plant
// in use and the `ftc campaign` spec they make. The design, the run ids, the seeds and the
// envelope are the Rust crate's (crates/ftc-campaign, through wasm); this only writes the
// file, so the page's spec is one `ftc campaign` reads as it is.

/** Metrics kept per run: the CLI's defaults and the command-quality figures. */
export const CAMPAIGN_METRICS = ['rms_error', 'max_error_overall', 'time_outside_constraint', 'largest_excursion', 'saturated_fraction', 'control_effort', 'time_at_limit', 'command_variation'];

/** The page's campaign seed (any u64 gives a different scrambling of the Sobol points). */
export const CAMPAIGN_SEED = 2023;

/**
 * The factors offered for a base scenario: `{id, label, unit, path, also, lo, hi}` with a
 * default range. The paper's plant takes per-axis faults (eq. 8); a rotor-level plant takes
 * faults of rotor 1 (the others are alike by symmetry, up to their spin direction).
 */
export function factorsFor(base) {
  const p = base.plant;
  const T = base.duration;
  const late = Math.max(0.5, Math.min(T - 0.5, T - 1));
  const both = [
    { id: 'disturbance_scale', label: 'Disturbance scale s_d', unit: '', path: 'plant.disturbance.scale', lo: 0, hi: 3 },
  ];
  if (!p.rotor_level) {
    return [
      { id: 'effectiveness', label: 'Remaining effectiveness l, all axes', unit: '', path: 'plant.effectiveness[0]', also: ['plant.effectiveness[1]', 'plant.effectiveness[2]'], lo: 0.05, hi: 1 },
      { id: 'com_offset_x', label: 'CoM offset Δx', unit: 'm', path: 'plant.com_offset[0]', lo: -0.12, hi: 0.12 },
      { id: 'fault_time', label: 'Loss-of-effectiveness onset', unit: 's', path: 'plant.fault_time', lo: 1, hi: late },
      { id: 'com_offset_time', label: 'CoM shift onset', unit: 's', path: 'plant.com_offset_time', lo: 1, hi: late },
      { id: 'stuck_x', label: 'Stuck roll moment ū_x', unit: 'N·m', path: 'plant.stuck_moment[0]', lo: -5, hi: 5 },
      ...both,
    ];
  }
  const arm = p.rotors.arm_length;
  const round = (v) => Number(v.toPrecision(3));
  return [
    { id: 'rotor1_effectiveness', label: 'Rotor 1 remaining effectiveness e₁', unit: '', path: 'plant.rotors.effectiveness[0]', lo: 0, hi: 1 },
    { id: 'rotor1_time', label: 'Rotor 1 fault onset', unit: 's', path: 'plant.rotors.effectiveness_time[0]', lo: 1, hi: late },
    { id: 'com_offset_x', label: 'CoM offset Δx', unit: 'm', path: 'plant.com_offset[0]', lo: round(-0.3 * arm), hi: round(0.3 * arm) },
    { id: 'com_offset_time', label: 'CoM shift onset', unit: 's', path: 'plant.com_offset_time', lo: 1, hi: late },
    ...both,
  ];
}

/** The default pair of factors for a base: effectiveness × CoM offset on the paper's plant,
 * rotor loss × its onset at rotor level. */
export function defaultFactors(base) {
  const f = factorsFor(base);
  return [f[0], f[1]];
}

/**
 * The `ftc campaign` spec: `base` (a scenario object, the page's run as it starts), two
 * factors `{id, lo, hi}` picked from `factorsFor(base)`, a Sobol design of `runs` points.
 * The envelope is left to the crate's default (the one `ftc campaign` uses).
 */
export function buildSpec(base, picks, runs, seed = CAMPAIGN_SEED) {
  const known = factorsFor(base);
  if (picks.length !== 2) throw new Error(`a campaign here takes two factors, not ${picks.length}`);
  if (picks[0].id === picks[1].id) throw new Error(`pick two different factors (both are \`${picks[0].id}\`)`);
  const factors = picks.map((pick, i) => {
    const f = known.find((k) => k.id === pick.id);
    if (!f) throw new Error(`factor ${i + 1}: \`${pick.id}\` is not one of ${known.map((k) => k.id).join(', ')} for this plant`);
    if (!(Number.isFinite(pick.lo) && Number.isFinite(pick.hi) && pick.lo < pick.hi)) {
      throw new Error(`factor ${i + 1} (${f.label}): range [${pick.lo}, ${pick.hi}] must be finite with min < max`);
    }
    const out = { path: f.path, name: f.id, range: [pick.lo, pick.hi] };
    if (f.also) out.also = f.also;
    return out;
  });
  const b = structuredClone(base);
  return {
    name: `browser-${b.name.replace(/[^A-Za-z0-9_.-]+/g, '_')}`,
    description: `Browser campaign: ${picks.map((p) => p.id).join(' × ')} over ${runs} Sobol points on ${b.name}`,
    base: b,
    factors,
    design: { type: 'sobol', runs },
    seed,
    metrics: CAMPAIGN_METRICS,
  };
}

/** The RMS error of a row for the map's colour: the largest of the three axes (rad). */
export function rowRms(row, columns) {
  const idx = ['rms_error_x', 'rms_error_y', 'rms_error_z'].map((c) => columns.metrics.indexOf(c));
  let m = 0;
  for (const i of idx) if (i >= 0 && row.metrics[i] !== null) m = Math.max(m, row.metrics[i]);
  return m;
}

/** Rows as CSV, the Parquet columns in their order (numbers in shortest round-trip form). */
export function rowsCsv(rows, columns) {
  const head = ['id', 'seed', ...columns.factors, 'failed', 'failure_time', ...columns.metrics];
  const cell = (v) => (v === null || v === undefined ? '' : String(v));
  const lines = [head.join(',')];
  for (const r of [...rows].sort((a, b) => a.id - b.id)) {
    lines.push([r.id, r.seed, ...r.factors, r.failed, r.failure_time, ...r.metrics].map(cell).join(','));
  }
  return lines.join('\n') + '\n';
}
