"""Planner benchmarks from Kautham benchmark files (docs/benchmarking.md).

    from kauthpy.bench.runner import plan_benchmark, run_benchmark
    from kauthpy.bench.report import build_report, summary_table

    plan = plan_benchmark("benchmarking_PRM.xml")            # configurations, seeds, digest
    outcome = run_benchmark(plan, "results", seed=1, jobs=2)  # resumes what is already stored
    print(summary_table(build_report("results").summaries))

Modules: plan (configurations, jobs, seeds), zygote (one process per run), runner (run, resume,
executors), store (the Planner Arena SQLite database), log (OMPL's
benchmark log format), report (console table, PNG plots, HTML).
"""
