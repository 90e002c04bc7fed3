include: "workflow/Snakefile"


# Snakemake never takes its default target from an included file (it restores
# the includer's default after every include), so without this alias a bare
# `snakemake` run from the repository root would find nothing to do.
rule default:
    default_target: True
    input:
        all_targets,
