"""The bodies of `sandgen bench ...`: one module per benchmark, each measuring and returning its report
(the command line in services.cli parses the options and prints).

    geometry.py           bench geometry: synth, metrics, minimum sphere and meshing rates
    resolution.py         bench resolution: the descriptors' bias at 600 vertices against a finer template
    sampling.py           bench sampling: sampling cost and quality against the number of steps
    fidelity.py           bench fidelity: a model's fidelity acceptance (also what `sandgen fit`'s report card measures)
    latents.py            bench latents: where generated latents lose the training latents' spread
    conditional.py        bench conditional: targeted against unconditional generation on the paper's ranges
    pipeline.py           bench pipeline: grains end to end in service mode
    catalog.py            bench catalog: insert rate and query latency of the catalog on PostgreSQL
    assembly.py           bench assembly: pour wall time and grains per second
    assembly_deficit.py   bench assembly-deficit: an assembly on an empty catalog, unconditional against conditional
    assembly_fidelity.py  bench assembly-fidelity: assemblies of generated against training grains
    clumps.py             bench clumps: multi-sphere clumps against their meshes
    reliability.py        bench reliability: the test records judged and summed
    auth_flood.py         bench auth-flood: a valid key's answers while wrong keys flood the API
    cost.py               bench cost: the worker CPU one API key can cause in an hour
"""
