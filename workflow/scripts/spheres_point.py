"""Rule spheres_point: one collision of a sweep (restitution.spheres.sweep, ch. 5.3)."""

from dataclasses import asdict

from restitution.io import write_dataset
from restitution.spheres.sweep import Point, run, summarise
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
point = Point(**snakemake.params.point)  # noqa: F821
sigma = snakemake.params.sigma  # noqa: F821
log.info("point %s, sigma = %g", point.name, sigma)


def progress(steps, t, contacts, gap):
    log.info("step %d: t = %.5g, %d delta-collisions, least gap %.3g", steps, t, contacts, gap)


summary = summarise(run(point, sigma=sigma, progress=progress))
log.info("%d delta-collisions, epsilon = %.6f, duration %.4f, %d overshoots, %d rollbacks, "
         "energy error %.2g, %.1f s", int(summary.n_contacts), float(summary.epsilon),
         float(summary.contact_duration), int(summary.overshoots), int(summary.rollbacks),
         float(summary.energy_error), float(summary.wall_time_s))  # fmt: skip
write_dataset(summary, snakemake.output[0], config=asdict(point) | {"sigma": sigma},  # noqa: F821
              seed=point.seed, workflow_rule="spheres_point")  # fmt: skip
