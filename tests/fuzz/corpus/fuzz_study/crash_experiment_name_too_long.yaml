# The paper's simulation studtrajee.
rows:
  - name: —marm_staine wave
    experiment: ../experiments/table2/fastkit_cylindri,,,,,,,,,,,,,,,,z,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,ot6rëù”›,,,,,,,,,,,,,,,,,,,,,,,,,z,,,,,,,,,,,,,on,,,,,,,,,,,,,,,,,,,z,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,ot6rë,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,ot6ù”›,,,,,,,,,,,,,,,,,,,,,,,,,z,,,,,,,,,,,,,on,,,,,,,,,,,,,,,,,,,,,,,z,,,,,,,,,,,,,oí”””””””,,,,,,,,,,;ot 3.99e-2], forble2/fastkit_rectangle.yaml
    paper: {failed_before: true, rmse_after: [6.68e-31, 2.80e-3, 3.99e-2], force_after: 6.1, direct_after: 54.5
,            controller_time: 0.0p6, net_time: 2.29}
