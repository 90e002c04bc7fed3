"""Rule spheres_collision: one head-on collision of identical unit spheres (ch. 5.2)."""

from restitution.io import write_dataset
from restitution.spheres import collide
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
scene = dict(snakemake.params.scene)  # noqa: F821
sigma = snakemake.config["spheres"]["sigma"]  # noqa: F821
log.info("scene %s: %s, sigma = %g", snakemake.wildcards.scene, scene, sigma)  # noqa: F821


def progress(steps, t, contacts, gap):
    log.info("step %d: t = %.5g, %d delta-collisions, least gap %.3g", steps, t, contacts, gap)


record = collide(scene["omega_max"], scene["v"], n_max=scene["n_max"], sigma=sigma,
                 initial_excitation=scene["noise"], seed=scene["seed"],
                 progress=progress)  # fmt: skip
a = record.attrs
log.info("%d modes per sphere, %d delta-collisions, epsilon = %.6f, contact duration %.4f, "
         "%d overshoots, energy error %.2g, %.1f s", a["n_modes"][0], a["n_contacts"],
         a["restitution_coefficient"], a["contact_duration"], a["overshoots"], a["energy_error"],
         a["wall_time_s"])  # fmt: skip
write_dataset(record, snakemake.output[0], config=scene | {"sigma": sigma},  # noqa: F821
              seed=scene["seed"], workflow_rule="spheres_collision")  # fmt: skip
