# The hostile-input corpus: each case is a command line run in a copy of this folder, the exit
# code it must give and where its message must point (a regex for the start of the first
# line on stderr, before ': '). No case may change, add or remove any file of the folder.
# tests/test_hostile_corpus.py runs them; `links` are made in the copy before the cases run.
links:
  symlink: {nom_link.yaml: nom.yaml, aug_link.yaml: aug.yaml, sweep_link.csv: sweep.csv, nom_as.csv: nom.yaml,
            nom_as.png: nom.yaml, nom_as.ssd: nom.yaml, aug_as.csv: aug.yaml, plan_as.csv: plan_bad_mode.yaml,
            dangling.yaml: nothere.yaml}
  hardlink: {nom_hard.yaml: nom.yaml, aug_hard.yaml: aug.yaml, sweep_hard.csv: sweep.csv}
cases:
  - run: "diff nom.yaml aug.yaml -o aug.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "diff nom.yaml aug.yaml -o nom.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "diff nom.yaml aug.yaml -o aug_link.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "diff nom.yaml aug.yaml -o aug_hard.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "diff nom.yaml aug.yaml --format json -o aug.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "report sweep.csv -o sweep.csv"
    exit: 2
    at: '<option --out>:1:1'
  - run: "report sweep.csv -o sweep_link.csv"
    exit: 2
    at: '<option --out>:1:1'
  - run: "report sweep.csv -o sweep.manifest.json"
    exit: 2
    at: '<option --out>:1:1'
  - run: "report sweep.csv -o sweep.thresholds.csv"
    exit: 2
    at: '<option --out>:1:1'
  - run: "report sweep.csv --nominal nom.yaml -o nom.yaml"
    exit: 2
    at: '<option --out>:1:1'
  - run: "report sweep.csv -o aug.yaml"
    exit: 2
    at: '<option --out>:1:1'
  - run: "fmea sweep.csv -o sweep.csv"
    exit: 2
    at: '<option --out>:1:1'
  - run: "fmea sweep.csv -o sweep_hard.csv"
    exit: 2
    at: '<option --out>:1:1'
  - run: "fmea sweep.csv -o sweep.thresholds.csv"
    exit: 2
    at: '<option --out>:1:1'
  - run: "plot sweep.csv -o sweep.csv"
    exit: 2
    at: '<option --out-dir>:1:1'
  - run: "convert nom.yaml -o nom.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "convert nom.yaml -o nom_link.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "convert nom.yaml -o nom_hard.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "convert nom.yaml -o ./nom.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "convert nom.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "convert nom.yaml --in-place -o other.yaml"
    exit: 2
    at: '<option --in-place>:1:1'
  - run: "convert nom.ssd -o nom.ssd"
    exit: 2
    at: '<option --output>:1:1'
  - run: "augment nom.yaml -o nom.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "augment nom.yaml -o nom_link.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "augment aug.yaml -o aug_hard.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "augment nom.yaml --select sel_bad_key.yaml -o sel_bad_key.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "scale aug.yaml -o aug.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "scale aug.yaml -o aug_link.yaml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "scale aug.yaml --in-place -o other.yaml"
    exit: 2
    at: '<option --in-place>:1:1'
  - run: "set aug.yaml open1.active=true -o aug.yaml"
    exit: 2
    at: '<option --out>:1:1'
  - run: "set aug.yaml open1.active=true -o aug_link.yaml"
    exit: 2
    at: '<option --out>:1:1'
  - run: "set aug.yaml open1.active=true"
    exit: 2
    at: '<option --out>:1:1'
  - run: "ssp export nom.ssd -o nom.ssd"
    exit: 2
    at: '<option --output>:1:1'
  - run: "ssp export nom.yaml -o nom_as.ssd"
    exit: 2
    at: '<option --output>:1:1'
  - run: "simulate nom.yaml -o nom_as.csv"
    exit: 2
    at: '<option --out>:1:1'
  - run: "simulate nom.yaml --plot nom_as.png"
    exit: 2
    at: '<option --plot>:1:1'
  - run: "sweep aug.yaml -f open1.active -o aug_as.csv"
    exit: 2
    at: '<option --out>:1:1'
  - run: "sweep aug.yaml --plan plan_bad_mode.yaml -o plan_as.csv"
    exit: 2
    at: '<option --out>:1:1'
  - run: "convert nom.yaml -o /proc/x.yaml"
    exit: 2
    at: '/proc/x.yaml(/\S+)?:1:1'
  - run: "convert nom.yaml -o nom.yaml/x.yaml"
    exit: 2
    at: 'nom.yaml/x.yaml(/\S+)?:1:1'
  - run: "convert nom.yaml -o /sys/x.yaml"
    exit: 2
    at: '/sys/x.yaml(/\S+)?:1:1'
  - run: "augment nom.yaml -o /proc/x.yaml"
    exit: 2
    at: '/proc/x.yaml(/\S+)?:1:1'
  - run: "augment nom.yaml -o nom.yaml/x.yaml"
    exit: 2
    at: 'nom.yaml/x.yaml(/\S+)?:1:1'
  - run: "augment nom.yaml -o /sys/x.yaml"
    exit: 2
    at: '/sys/x.yaml(/\S+)?:1:1'
  - run: "set aug.yaml open1.active=true -o /proc/x.yaml"
    exit: 2
    at: '/proc/x.yaml(/\S+)?:1:1'
  - run: "set aug.yaml open1.active=true -o nom.yaml/x.yaml"
    exit: 2
    at: 'nom.yaml/x.yaml(/\S+)?:1:1'
  - run: "set aug.yaml open1.active=true -o /sys/x.yaml"
    exit: 2
    at: '/sys/x.yaml(/\S+)?:1:1'
  - run: "ssp export nom.yaml -o /proc/x.ssd"
    exit: 2
    at: '/proc/x.ssd(/\S+)?:1:1'
  - run: "ssp export nom.yaml -o nom.yaml/x.ssd"
    exit: 2
    at: 'nom.yaml/x.ssd(/\S+)?:1:1'
  - run: "ssp export nom.yaml -o /sys/x.ssd"
    exit: 2
    at: '/sys/x.ssd(/\S+)?:1:1'
  - run: "diff nom.yaml aug.yaml -o /proc/x.yaml"
    exit: 2
    at: '/proc/x.yaml(/\S+)?:1:1'
  - run: "diff nom.yaml aug.yaml -o nom.yaml/x.yaml"
    exit: 2
    at: 'nom.yaml/x.yaml(/\S+)?:1:1'
  - run: "diff nom.yaml aug.yaml -o /sys/x.yaml"
    exit: 2
    at: '/sys/x.yaml(/\S+)?:1:1'
  - run: "report sweep.csv -o /proc/x.html"
    exit: 2
    at: '/proc/x.html(/\S+)?:1:1'
  - run: "fmea sweep.csv -o /proc/x.csv"
    exit: 2
    at: '/proc/x.csv(/\S+)?:1:1'
  - run: "fmea sweep.csv -o nom.yaml/x.csv"
    exit: 2
    at: 'nom.yaml/x.csv(/\S+)?:1:1'
  - run: "fmea sweep.csv -o /sys/x.csv"
    exit: 2
    at: '/sys/x.csv(/\S+)?:1:1'
  - run: "plot sweep.csv -o nom.yaml/x"
    exit: 2
    at: 'nom.yaml/x(/\S+)?:1:1'
  - run: "convert nom.yaml -o folder.xml"
    exit: 2
    at: 'folder.xml:1:1'
  - run: "simulate nom.yaml -o /proc/x.csv"
    exit: 2
    at: '/proc/x.csv:1:1'
  - run: "simulate nom.yaml -o nom.yaml/x.csv"
    exit: 2
    at: 'nom.yaml/x.csv:1:1'
  - run: "simulate nom.yaml --plot /proc/x.png"
    exit: 2
    at: '/proc/x.png:1:1'
  - run: "sweep aug.yaml -f open1.active -j 1 -o /proc/x.csv"
    exit: 2
    at: '/proc/x\.\S+:1:1'
  - run: "sweep aug.yaml -f open1.active -j 1 -o nom.yaml/x.csv"
    exit: 2
    at: 'nom.yaml(/x\.\S+)?:1:1'
  - run: "scale aug.yaml --no-verify -o /proc/x.yaml"
    exit: 2
    at: '/proc/x.yaml:1:1'
  - run: "validate nothere.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "show nothere.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "compile nothere.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "simulate nothere.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "check nothere.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "faults nothere.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "convert nothere.yaml -o out.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "augment nothere.yaml -o out.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "set nothere.yaml a.intensity=1 -o out.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "scale nothere.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "sweep nothere.yaml -o out.csv"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "ssp export nothere.yaml -o out.ssd"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "diff nothere.yaml aug.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "diff nom.yaml nothere.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "validate folder.yaml"
    exit: 2
    at: 'folder.yaml:1:1'
  - run: "validate dangling.yaml"
    exit: 2
    at: 'dangling.yaml:1:1'
  - run: "check m_ok.yaml -r nothere.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "check m_ok.yaml -r folder.yaml"
    exit: 2
    at: 'folder.yaml:1:1'
  - run: "augment nom.yaml --select nothere.yaml -o out.yaml"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "augment nom.yaml --select folder.yaml -o out.yaml"
    exit: 2
    at: 'folder.yaml:1:1'
  - run: "sweep aug.yaml --plan nothere.yaml -o out.csv"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "plot nothere.csv"
    exit: 2
    at: 'nothere.csv:1:1'
  - run: "plot folder.csv"
    exit: 2
    at: 'folder.csv:1:1'
  - run: "report nothere.csv -o out.html"
    exit: 2
    at: 'nothere.csv:1:1'
  - run: "fmea nothere.csv -o out.csv"
    exit: 2
    at: 'nothere.csv:1:1'
  - run: "compare nothere.csv res_ok.csv"
    exit: 2
    at: 'nothere.csv:1:1'
  - run: "compare res_ok.csv folder.csv"
    exit: 2
    at: 'folder.csv:1:1'
  - run: "validate /etc/passwd"
    exit: 2
    at: '/etc/passwd:1:1'
  - run: "validate y_tab.yaml"
    exit: 2
    at: 'y_tab.yaml:4:1'
  - run: "validate y_unclosed.yaml"
    exit: 2
    at: 'y_unclosed.yaml:5:1'
  - run: "validate y_dupkey.yaml"
    exit: 2
    at: 'y_dupkey.yaml:3:1'
  - run: "validate y_anchor.yaml"
    exit: 2
    at: 'y_anchor.yaml:4:5'
  - run: "validate y_bomb.yaml"
    exit: 2
    at: 'y_bomb.yaml:1:4'
  - run: "validate y_pytag.yaml"
    exit: 2
    at: 'y_pytag.yaml:3:14'
  - run: "validate y_tag.yaml"
    exit: 2
    at: 'y_tag.yaml:3:13'
  - run: "validate y_merge.yaml"
    exit: 2
    at: 'y_merge.yaml:3:7'
  - run: "validate y_latin1.yaml"
    exit: 2
    at: 'y_latin1.yaml:3:1'
  - run: "validate y_empty.yaml"
    exit: 2
    at: 'y_empty.yaml:1:1'
  - run: "validate y_list_top.yaml"
    exit: 2
    at: 'y_list_top.yaml:1:1'
  - run: "validate y_scalar_top.yaml"
    exit: 2
    at: 'y_scalar_top.yaml:1:1'
  - run: "validate y_no_version.yaml"
    exit: 2
    at: 'y_no_version.yaml:1:1'
  - run: "validate y_version2.yaml"
    exit: 2
    at: 'y_version2.yaml:1:6'
  - run: "validate y_no_model.yaml"
    exit: 2
    at: 'y_no_model.yaml:1:1'
  - run: "validate y_unknown_key.yaml"
    exit: 2
    at: 'y_unknown_key.yaml:3:1'
  - run: "validate y_components_map.yaml"
    exit: 2
    at: 'y_components_map.yaml:3:13'
  - run: "validate y_component_noname.yaml"
    exit: 2
    at: 'y_component_noname.yaml:4:5'
  - run: "validate y_component_badname.yaml"
    exit: 2
    at: 'y_component_badname.yaml:4:12'
  - run: "validate y_component_extra.yaml"
    exit: 2
    at: 'y_component_extra.yaml:4:43'
  - run: "validate y_deep.yaml"
    exit: 2
    at: 'y_deep.yaml:3:77'
  - run: "validate y_bigint.yaml"
    exit: 2
    at: 'y_bigint.yaml:4:55'
  - run: "validate y_nul.yaml"
    exit: 2
    at: 'y_nul.yaml:1:1'
  - run: "validate y_bom_dup.yaml"
    exit: 2
    at: 'y_bom_dup.yaml:2:1'
  - run: "validate y_controlchar.yaml"
    exit: 2
    at: 'y_controlchar.yaml:1:1'
  - run: "validate y_odd_indent.yaml"
    exit: 2
    at: 'y_odd_indent.yaml:5:10'
  - run: "validate y_two_docs.yaml"
    exit: 2
    at: 'y_two_docs.yaml:3:1'
  - run: "validate y_int_version.yaml"
    exit: 2
    at: 'y_int_version.yaml:1:6'
  - run: "validate m_unknown_type.yaml"
    exit: 2
    at: 'm_unknown_type.yaml:4:22'
  - run: "validate m_unknown_type2.yaml"
    exit: 2
    at: 'm_unknown_type2.yaml:4:22'
  - run: "validate m_dup_comp.yaml"
    exit: 2
    at: 'm_dup_comp.yaml:5:12'
  - run: "validate m_unknown_param.yaml"
    exit: 2
    at: 'm_unknown_param.yaml:4:52'
  - run: "validate m_wrong_unit.yaml"
    exit: 2
    at: 'm_wrong_unit.yaml:4:55'
  - run: "validate m_bad_quantity.yaml"
    exit: 2
    at: 'm_bad_quantity.yaml:4:55'
  - run: "validate m_bad_number.yaml"
    exit: 2
    at: 'm_bad_number.yaml:4:55'
  - run: "validate m_negative_R.yaml"
    exit: 2
    at: 'm_negative_R.yaml:4:55'
  - run: "validate m_nan_param.yaml"
    exit: 2
    at: 'm_nan_param.yaml:4:55'
  - run: "validate m_inf_param.yaml"
    exit: 2
    at: 'm_inf_param.yaml:4:55'
  - run: "validate m_list_param.yaml"
    exit: 2
    at: 'm_list_param.yaml:4:55'
  - run: "validate m_unknown_port.yaml"
    exit: 2
    at: 'm_unknown_port.yaml:9:6'
  - run: "validate m_unknown_comp_conn.yaml"
    exit: 2
    at: 'm_unknown_comp_conn.yaml:8:12'
  - run: "validate m_port_twice.yaml"
    exit: 2
    at: 'm_port_twice.yaml:10:6'
  - run: "validate m_bad_ref.yaml"
    exit: 2
    at: 'm_bad_ref.yaml:10:5'
  - run: "validate m_domain_mix.yaml"
    exit: 2
    at: 'm_domain_mix.yaml:8:12'
  - run: "validate m_single_port.yaml"
    exit: 2
    at: 'm_single_port.yaml:10:5'
  - run: "validate m_unknown_output.yaml"
    exit: 2
    at: 'm_unknown_output.yaml:10:11'
  - run: "validate m_unknown_init.yaml"
    exit: 2
    at: 'm_unknown_init.yaml:5:71'
  - run: "validate m_t_end_negative.yaml"
    exit: 2
    at: 'm_t_end_negative.yaml:10:21'
  - run: "validate m_t_end_inf.yaml"
    exit: 2
    at: 'm_t_end_inf.yaml:10:21'
  - run: "validate m_t_end_text.yaml"
    exit: 2
    at: 'm_t_end_text.yaml:10:21'
  - run: "validate m_solver.yaml"
    exit: 2
    at: 'm_solver.yaml:10:22'
  - run: "validate m_rtol.yaml"
    exit: 2
    at: 'm_rtol.yaml:10:20'
  - run: "validate m_interval.yaml"
    exit: 2
    at: 'm_interval.yaml:10:36'
  - run: "validate m_unconnected_input.yaml"
    exit: 2
    at: 'm_unconnected_input.yaml:4:5'
  - run: "validate m_subsystem_missing.yaml"
    exit: 2
    at: 'm_subsystem_missing.yaml:4:21'
  - run: "validate m_subsystem_cycle.yaml"
    exit: 2
    at: 'm_subsystem_cycle.yaml:4:21'
  - run: "validate m_subsystem_passwd.yaml"
    exit: 2
    at: 'm_subsystem_passwd.yaml:4:21'
  - run: "validate m_fault_unknown_element.yaml"
    exit: 2
    at: 'm_fault_unknown_element.yaml:11:5'
  - run: "validate m_fault_intensity.yaml"
    exit: 2
    at: 'm_fault_intensity.yaml:11:5'
  - run: "check m_req_syntax.yaml"
    exit: 2
    at: 'm_req_syntax.yaml:11:24'
  - run: "check m_req_signal.yaml"
    exit: 2
    at: 'm_req_signal.yaml:11:24'
  - run: "check m_req_escape.yaml"
    exit: 2
    at: 'm_req_escape.yaml:11:24'
  - run: "simulate m_singular.yaml"
    exit: 2
    at: 'm_singular.yaml:4:5'
  - run: "compile m_singular.yaml"
    exit: 2
    at: 'm_singular.yaml:4:5'
  - run: "simulate m_t_end_inf.yaml"
    exit: 2
    at: 'm_t_end_inf.yaml:10:21'
  - run: "check m_req_none.yaml"
    exit: 2
    at: 'm_req_none.yaml:1:1'
  - run: "check m_ok.yaml -r r_bad.yaml"
    exit: 2
    at: 'r_bad.yaml:2:24'
  - run: "check m_ok.yaml -r r_not_list.yaml"
    exit: 2
    at: 'r_not_list.yaml:1:15'
  - run: "check m_ok.yaml -r r_syntax.yaml"
    exit: 2
    at: 'r_syntax.yaml:2:1'
  - run: "check m_sim_fails.yaml"
    exit: 3
    at: 'simulation failed'
  - run: "simulate m_sim_fails.yaml"
    exit: 3
    at: 'error'
  - run: "augment nom.yaml --select sel_bad_domain.yaml -o out.yaml"
    exit: 2
    at: 'sel_bad_domain.yaml:1:10'
  - run: "augment nom.yaml --select sel_bad_key.yaml -o out.yaml"
    exit: 2
    at: 'sel_bad_key.yaml:1:1'
  - run: "augment nom.yaml --select sel_syntax.yaml -o out.yaml"
    exit: 2
    at: 'sel_syntax.yaml:2:1'
  - run: "sweep aug.yaml --plan plan_bad_mode.yaml -o out.csv"
    exit: 2
    at: 'plan_bad_mode.yaml:1:1'
  - run: "sweep aug.yaml --plan plan_syntax.yaml -o out.csv"
    exit: 2
    at: 'plan_syntax.yaml:2:1'
  - run: "sweep aug.yaml --plan plan_bad_key.yaml -o out.csv"
    exit: 2
    at: 'plan_bad_key.yaml:1:1'
  - run: "validate x_not_wellformed.xml"
    exit: 2
    at: 'x_not_wellformed.xml:1:46'
  - run: "validate x_xxe.xml"
    exit: 2
    at: 'x_xxe.xml:2:1'
  - run: "validate x_billion.xml"
    exit: 2
    at: 'x_billion.xml:2:1'
  - run: "validate x_xinclude.xml"
    exit: 2
    at: 'x_xinclude.xml:2:71'
  - run: "validate x_wrong_root.xml"
    exit: 2
    at: 'x_wrong_root.xml:2:1'
  - run: "validate x_empty.xml"
    exit: 2
    at: 'x_empty.xml:1:1'
  - run: "validate x_unknown_element.xml"
    exit: 2
    at: 'x_unknown_element.xml:3:3'
  - run: "validate x_unknown_type.xml"
    exit: 2
    at: 'x_unknown_type.xml:3:24'
  - run: "validate x_bad_unit.xml"
    exit: 2
    at: 'x_bad_unit.xml:4:5'
  - run: "validate x_unknown_port.xml"
    exit: 2
    at: 'x_unknown_port.xml:9:5'
  - run: "validate x_unknown_attr.xml"
    exit: 2
    at: 'x_unknown_attr.xml:2:18'
  - run: "validate s_not_zip.ssp"
    exit: 2
    at: 's_not_zip.ssp:1:1'
  - run: "validate s_slip.ssp"
    exit: 2
    at: 's_slip.ssp:1:1'
  - run: "validate s_no_ssd.ssp"
    exit: 2
    at: 's_no_ssd.ssp:1:1'
  - run: "validate s_bomb.ssp"
    exit: 2
    at: 's_bomb.ssp:1:1'
  - run: "validate s_wrong_ns.ssd"
    exit: 2
    at: 's_wrong_ns.ssd:2:29'
  - run: "validate s_bad_version.ssd"
    exit: 2
    at: 's_bad_version.ssd:2:101'
  - run: "validate s_garbage.ssd"
    exit: 2
    at: 's_garbage.ssd:1:1'
  - run: "plot t_binary.csv -o out"
    exit: 2
    at: 't_binary.csv:1:1'
  - run: "plot t_header.csv -o out"
    exit: 2
    at: 't_header.csv:1:1'
  - run: "plot t_cells.csv -o out"
    exit: 2
    at: 't_cells.csv:2:1'
  - run: "plot t_bad_cell.csv -o out"
    exit: 2
    at: 't_bad_cell.csv:2:1'
  - run: "plot t_empty.csv -o out"
    exit: 2
    at: 't_empty.csv:1:1'
  - run: "fmea t_binary.csv -o out.csv"
    exit: 2
    at: 't_binary.csv:1:1'
  - run: "report t_header.csv -o out.html"
    exit: 2
    at: 't_header.csv:1:1'
  - run: "plot tm.csv -o out"
    exit: 2
    at: 'tm.manifest.json:1:2'
  - run: "report tm.csv -o out.html"
    exit: 2
    at: 'tm.manifest.json:1:2'
  - run: "plot tl.csv -o out"
    exit: 2
    at: 'tl.manifest.json:1:1'
  - run: "report tl.csv -o out.html"
    exit: 2
    at: 'tl.manifest.json:1:1'
  - run: "plot tn.csv -o out"
    exit: 2
    at: 'tn.manifest.json:1:1'
  - run: "report tn.csv -o out.html"
    exit: 2
    at: 'tn.manifest.json:1:1'
  - run: "fmea tn.csv -o out.csv"
    exit: 2
    at: 'tn.manifest.json:1:1'
  - run: "plot tp.csv --signals C1.v --scenarios s000001 -o out"
    exit: 2
    at: 'tp.manifest.json:1:1'
  - run: "report sweep.csv --nominal other_nom.yaml -o out.html"
    exit: 2
    at: 'other_nom.yaml:2:8'
  - run: "report sweep.csv --nominal nothere.yaml -o out.html"
    exit: 2
    at: 'nothere.yaml:1:1'
  - run: "compare res_binary.csv res_ok.csv"
    exit: 2
    at: 'res_binary.csv:1:1'
  - run: "compare res_header.csv res_ok.csv"
    exit: 2
    at: 'res_header.csv:1:1'
  - run: "simulate nom.yaml --set R1.R"
    exit: 2
    at: '<option --set>:1:\d+'
  - run: "simulate nom.yaml --set R1.R=1 --set R1.R=2"
    exit: 2
    at: '<option --set>:1:\d+'
  - run: "simulate nom.yaml --set R1.R=inf"
    exit: 2
    at: '<option --set>:1:\d+'
  - run: "simulate nom.yaml --set R9.R=1"
    exit: 2
    at: '<option --set>:1:\d+'
  - run: "simulate nom.yaml --set R1.Q=1"
    exit: 2
    at: '<option --set>:1:\d+'
  - run: "simulate nom.yaml --set R1.R=3kg"
    exit: 2
    at: '<option --set>:1:\d+'
  - run: "simulate nom.yaml --set C1.q.start=1"
    exit: 2
    at: '<option --set>:1:\d+'
  - run: "check aug.yaml --set nothere.intensity=1"
    exit: 2
    at: '<option --set>:1:\d+'
  - run: "check aug.yaml --set shortToGround1.intensity=3"
    exit: 2
    at: 'aug.yaml:40:\d+'
  - run: "simulate nom.yaml --t-end inf"
    exit: 2
    at: '<option --t-end>:1:1'
  - run: "simulate nom.yaml --t-end nan"
    exit: 2
    at: '<option --t-end>:1:1'
  - run: "simulate nom.yaml --t-end -1"
    exit: 2
    at: '<option --t-end>:1:1'
  - run: "simulate nom.yaml --solver Euler"
    exit: 2
    at: '<option --solver>:1:1'
  - run: "simulate nom.yaml --vars C1.nothere"
    exit: 2
    at: '<option --vars>:1:\d+'
  - run: "simulate nom.yaml --plot x.yaml"
    exit: 2
    at: '<option --plot>:1:1'
  - run: "simulate nom.yaml --out x.txt"
    exit: 2
    at: '<option --out>:1:1'
  - run: "compile nom.yaml --emit asm"
    exit: 2
    at: '<option --emit>:1:1'
  - run: "compare res_ok.csv res_ok.csv --tol 0"
    exit: 2
    at: '<option --tol>:1:1'
  - run: "compare res_ok.csv res_ok.csv --vars nothere"
    exit: 2
    at: '<option --vars>:1:\d+'
  - run: "diff nom.yaml aug.yaml --format pdf"
    exit: 2
    at: '<option --format>:1:1'
  - run: "diff aug.yaml nom.yaml"
    exit: 2
    at: 'aug.yaml:46:5'
  - run: "plot sweep.csv --format gif -o out"
    exit: 2
    at: '<option --format>:1:\d+'
  - run: "plot sweep.csv --trajectory x -o out --scenarios s000001"
    exit: 2
    at: '<option --trajectory>:1:1'
  - run: "plot sweep.csv --scenarios s000001 -o out"
    exit: 2
    at: '<option --scenarios>:1:1'
  - run: "plot sweep.csv --signals C1.v -o out"
    exit: 2
    at: '<option --signals>:1:1'
  - run: "plot sweep.csv --signals C1.v --scenarios s999999 -o out"
    exit: 2
    at: '<option --scenarios>:1:\d+'
  - run: "library show electrical.Resistr"
    exit: 2
    at: '<argument NAME>:1:1'
  - run: "library list --domain plasma"
    exit: 2
    at: '<option --domain>:1:\d+'
  - run: "sweep aug.yaml --tol -1 -o out.csv"
    exit: 2
    at: '<option --tol>:1:1'
  - run: "sweep aug.yaml --workers 0 -o out.csv"
    exit: 2
    at: '<option --workers>:1:1'
  - run: "sweep aug.yaml --batch -1 -o out.csv"
    exit: 2
    at: '<option --batch>:1:1'
  - run: "sweep aug.yaml -o out.txt"
    exit: 2
    at: '<option --out>:1:1'
  - run: "sweep aug.yaml -f bogus -o out.csv"
    exit: 2
    at: '<option --fault>:1:\d+'
  - run: "sweep aug.yaml -f nothere=0:1:0.1 -o out.csv"
    exit: 2
    at: '<option --fault>:1:\d+'
  - run: "sweep aug.yaml -f shortToGround1=0:1:x -o out.csv"
    exit: 2
    at: '<option --fault>:1:\d+'
  - run: "sweep aug.yaml -f open1.active --mode everything -o out.csv"
    exit: 2
    at: '<option --mode>:1:1'
  - run: "augment nom.yaml --domains plasma -o out.yaml"
    exit: 2
    at: '<option --domains>:1:\d+'
  - run: "augment nom.yaml --classes nothing -o out.yaml"
    exit: 2
    at: '<option --classes>:1:\d+'
  - run: "augment nom.yaml --kinds nothing -o out.yaml"
    exit: 2
    at: '<option --kinds>:1:\d+'
  - run: "augment nom.yaml --rules nothing -o out.yaml"
    exit: 2
    at: '<option --rules>:1:\d+'
  - run: "augment nom.yaml -o out.txt"
    exit: 2
    at: '<option --output>:1:1'
  - run: "scale aug.yaml --method guess"
    exit: 2
    at: '<option --method>:1:1'
  - run: "scale aug.yaml --faults nothere"
    exit: 2
    at: '<option --faults>:1:\d+'
  - run: "scale aug.yaml -o out.txt"
    exit: 2
    at: '<option --output>:1:1'
  - run: "ssp export nom.yaml -o out.ssd --version 3.0"
    exit: 2
    at: '<option --version>:1:1'
  - run: "ssp export nom.yaml -o out.xml"
    exit: 2
    at: '<option --output>:1:1'
  - run: "set aug.yaml open1 -o out.yaml"
    exit: 2
    at: '<argument ASSIGNMENTS>:1:\d+'
  - run: "set aug.yaml open1.active=true open1.active=false -o out.yaml"
    exit: 2
    at: '<argument ASSIGNMENTS>:1:\d+'
  - run: "set aug.yaml nothere.intensity=1 -o out.yaml"
    exit: 2
    at: 'aug.yaml:32:3'
  - run: "set aug.yaml shortToGround1.intensity=2 -o out.yaml"
    exit: 2
    at: 'aug.yaml:40:154'
  - run: "set aug.yaml shortToGround1.seed=-1 -o out.yaml"
    exit: 2
    at: 'aug.yaml:40:5'
  - run: "set aug.yaml shortToGround1.intensity=0.5 -o out.txt"
    exit: 2
    at: '<option --out>:1:1'
  - run: "check aug.yaml --set open1.active=maybe"
    exit: 2
    at: 'aug.yaml:33:\d+'
  - run: "report th_old.csv -o out.html"
    exit: 2
    at: 'th_old.thresholds.csv:1:1'
  - run: "report th_bad.csv -o out.html"
    exit: 2
    at: 'th_bad.thresholds.csv:3:53'
