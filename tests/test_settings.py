import dataclasses
import re
import warnings

import pytest

import neubot as nb

TABLE_A4 = {
    "dt": 0.0075,
    "g": 9.81,
    "rho": 1000,
    "c_d": 1,
    "c_t": 1,
    "p_magnet": 9,
    "module_mu": 0.4,
    "module_bounce": 0,
    "module_cfm": 0.15,
    "module_erp": 0.2,
    "joint_force_limit": 11,
    "world_cfm": 0.001,
    "world_erp": 0.2,
    "kp": 0.1,
    "ki": 0.0001,
    "kd": 0.07,
    "force": 5,
}
# Table A.4's genetic-algorithm variables are the genome's options since issue 18 (neubot 0.2).
TABLE_A4_GENOME = {"max_depth": 15, "max_modules": 15, "init_modules": 5, "encode_pmut": False}


def test_defaults_are_table_a4():
    s = nb.Settings()
    for name, value in TABLE_A4.items():
        assert getattr(s, name) == value, name
    assert s.module_mass is None and s.mass_for(0.1) == pytest.approx(1.0)  # neutral buoyancy


def test_table_a4_ga_variables_are_the_tree_genomes_defaults():
    g = nb.TreeGenome()
    for name, value in TABLE_A4_GENOME.items():
        assert getattr(g, name) == value, name
        assert not hasattr(nb.Settings(), name), name
    assert g.controller == "cpg"  # type_osc 2: oscillators
    names = {f.name for f in dataclasses.fields(nb.Settings)}
    assert not names & {"max_depth", "max_modules", "init_modules", "encode_pmut", "type_osc", "rot_vel"}
    with pytest.raises(TypeError, match="max_modules"):
        nb.Settings(max_modules=9)


@pytest.mark.parametrize(
    "line, belongs",
    [
        ("#max_modules=10", r"\[genome\] max_modules"),
        ("#max_depth=4", r"\[genome\] max_depth"),
        ("#init_modules=3", r"\[genome\] init_modules"),
        ("#encode_pmut=1", r"\[genome\] encode_pmut"),
        ("#type_osc=3", r"\[genome\] controller"),
        ("#rot_vel=0.4", r"\[genome\] rot_torque"),
    ],
)
def test_a_ga_variable_in_a_settings_file_warns_with_file_line_and_where_it_belongs(tmp_path, line, belongs):
    f = tmp_path / "thesis.txt"
    f.write_text(f"#dt=0.005\n{line} from the thesis\n#KD=0.035\n")
    key = line[1:].split("=")[0]
    with pytest.warns(UserWarning) as caught:
        s = nb.Settings.load(f)
    messages = [str(w.message) for w in caught]
    assert len(messages) == 1, messages
    assert messages[0].startswith(f"{f}:2: '{key}' is a genome option, not a setting"), messages[0]
    assert re.search(belongs, messages[0]), messages[0]
    assert caught[0].filename == __file__  # the caller's line, not one inside neubot
    assert (s.dt, s.kd) == (0.005, 0.035)  # the rest of the file is read
    assert s == nb.Settings(dt=0.005, kd=0.035)  # and the GA variable is ignored


def test_thesis_grammar_and_names(tmp_path):
    f = tmp_path / "settings.txt"
    f.write_text(
        "#dt=0.005 a smaller step\n#c_D=1.2e0 drag\n#Neubot_MU=0.5\n#jointForceLimit=20 N\n"
        "$shape=module.obj the mesh\nfree text line\n#KD=0.035\n"
    )
    s = nb.Settings.load(f)
    assert (s.dt, s.c_d, s.module_mu, s.joint_force_limit, s.kd) == (0.005, 1.2, 0.5, 20, 0.035)
    assert s.shape == str(tmp_path / "module.obj")  # a relative file is found beside the settings file


def test_unknown_name_warns_with_file_and_line(tmp_path):
    f = tmp_path / "s.txt"
    f.write_text("#dt=0.0075\n#not_a_setting=3\n")
    with pytest.warns(UserWarning, match=r"s\.txt:2: unknown setting 'not_a_setting'") as caught:
        nb.Settings.load(f)
    assert caught[0].filename == __file__  # the caller's line, not one inside neubot


def test_bad_number_names_file_and_line(tmp_path):
    f = tmp_path / "s.txt"
    f.write_text("#dt=0.0075\n\n#KP=fast\n")
    with pytest.raises(ValueError, match=r"s\.txt:3: 'KP' needs a real number"):
        nb.Settings.load(f)
    f.write_text("#dt=-1\n")
    with pytest.raises(ValueError, match=r"s\.txt:1: Settings.dt must be in \[1e-06, 0.1\], got -1"):
        nb.Settings.load(f)


def test_save_load_round_trip(tmp_path):
    s = nb.Settings(dt=0.004, module_mass=1.1, seabed=False, kp=0.2, shape=str(tmp_path / "a.obj"))
    path = s.save(tmp_path / "out" / "settings.txt")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert nb.Settings.load(path) == s
    assert not list(path.parent.glob(".*.tmp"))  # the atomic write left nothing behind


def test_every_field_documented():
    for f in dataclasses.fields(nb.Settings):
        assert f.metadata["doc"], f.name
