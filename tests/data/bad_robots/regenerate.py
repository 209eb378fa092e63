#!/usr/bin/env python3
"""Regenerate the malformed robot descriptions from config/robots/bruce.yaml.

Each file breaks the real description in one way and marks the line its
error must point at with "# expect-error: KEY" (KEY "-" for a syntax error,
which has no key). tests/config/test_robot_loader.cpp reads the markers.
Run this after changing the schema of bruce.yaml, then review the diff.
"""
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.join(HERE, '..', '..', '..', 'config', 'robots', 'bruce.yaml')
src = open(SOURCE).read().split('\n')


def find(lines, pattern, start=0):
    for i in range(start, len(lines)):
        if re.search(pattern, lines[i]):
            return i
    raise LookupError(pattern)


def mark(line, key):
    return re.sub(r'\s*(#.*)?$', '', line) + f'  # expect-error: {key}'


def variant(name, header):
    def register(edit):
        lines = list(src)
        edit(lines)
        with open(os.path.join(HERE, name + '.yaml'), 'w') as out:
            out.write(f'# Malformed on purpose: {header}\n' + '\n'.join(lines))
        return edit
    return register


@variant('negative_femur', 'a negative link length')
def _(l):
    i = find(l, r'^    femur: 0.275'); l[i] = mark('    femur: -0.275', 'legs.links.femur')


@variant('missing_link', 'the tibia length is missing')
def _(l):
    i = find(l, r'^  links:'); j = find(l, r'^    tibia: 0.365')
    l[i] = mark(l[i], 'legs.links.tibia'); del l[j]


@variant('unknown_key', 'a key the schema does not know')
def _(l):
    i = find(l, r'^body:'); l.insert(i + 1, mark('  colour: red', 'body.colour'))


@variant('wrong_type', 'text where a number belongs')
def _(l):
    i = find(l, r'^    coxa:$'); j = find(l, r'^      max: 0.9', i)
    l[j] = mark('      max: wide', 'legs.joints.coxa.max')


@variant('limits_inverted', 'a joint limit min above max')
def _(l):
    i = find(l, r'^    femur:$'); j = find(l, r'^      min: -1.1', i); k = find(l, r'^      max: 0.6', i)
    l[j] = '      min: 0.6'; l[k] = mark('      max: -1.1', 'legs.joints.femur.max')


@variant('zero_mass', 'a zero total mass')
def _(l):
    i = find(l, r'^  with_battery:'); l[i] = mark('  with_battery: 0', 'mass.with_battery')


@variant('short_vector', 'a 2-element vector where 3 are needed')
def _(l):
    i = find(l, r'^  box_size:'); l[i] = mark('  box_size: [1.0, 0.35]', 'body.box_size')


@variant('duplicate_key', 'a key given twice')
def _(l):
    i = find(l, r'^    tibia: 0.365'); l.insert(i + 1, mark('    femur: 0.3', 'legs.links.femur'))


@variant('yaml_syntax', 'a YAML syntax error (unclosed list)')
def _(l):
    i = find(l, r'^  box_size:'); l[i] = mark('  box_size: [1.0, 0.35, 0.55', '-')


@variant('legs_outweigh_robot', 'six legs heavier than the whole robot')
def _(l):
    i = find(l, r'^  link_masses:'); l[i] = mark(l[i], 'legs.link_masses')
    for k in ('coxa', 'femur', 'tibia'):
        j = find(l, rf'^    {k}: 0\.[0-9]$', i); l[j] = f'    {k}: 4.0'


@variant('unreachable_stance', 'a stance height no leg can reach')
def _(l):
    i = find(l, r'^  height: 0.39'); l[i] = '  height: 1.5'
    j = find(l, r'^  rows:'); l[j] = mark(l[j], 'legs.rows')


@variant('nan_value', 'NaN as a number')
def _(l):
    i = find(l, r'^  foot_radius:'); l[i] = mark('  foot_radius: .nan', 'legs.foot_radius')


@variant('continuous_above_peak', 'continuous torque above peak torque')
def _(l):
    i = find(l, r'^    tibia:$'); j = find(l, r'^      continuous_torque: 21', i)
    l[j] = mark('      continuous_torque: 90', 'legs.joints.tibia.continuous_torque')


@variant('missing_section', 'the actuator section is missing')
def _(l):
    i = find(l, r'^actuator:'); j = find(l, r'^body:')
    del l[i:j]
    k = find(l, r'^name:'); l[k] = mark(l[k], 'actuator')


@variant('battery_inverted', 'mass without battery above mass with it')
def _(l):
    i = find(l, r'^  without_battery:'); l[i] = mark('  without_battery: 52', 'mass.without_battery')


@variant('section_not_mapping', 'a number where a section belongs')
def _(l):
    i = find(l, r'^  links:'); j = find(l, r'^  joints:')
    l[i:j] = [mark('  links: 0.7', 'legs.links')]


# Physically impossible robots (issue 16): each passed the syntax checks once
# and then made MuJoCo fail, or simulated nonsense with exit 0.
@variant('paper_thin_body', 'a body box 1 nm tall')
def _(l):
    i = find(l, r'^  box_size:'); l[i] = mark('  box_size: [1.0, 0.35, 1e-9]', 'body.box_size')


@variant('huge_body', 'a 5 m body box')
def _(l):
    i = find(l, r'^  box_size:'); l[i] = mark('  box_size: [5.0, 5.0, 5.0]', 'body.box_size')


@variant('body_underground', 'a body box reaching through the ground at stance height')
def _(l):
    i = find(l, r'^  box_size:'); l[i] = '  box_size: [1.0, 0.35, 1.2]'
    j = find(l, r'^body:'); l[j] = mark(l[j], 'body')


@variant('feather_link', 'a link of 1e-12 kg')
def _(l):
    i = find(l, r'^  link_masses:'); j = find(l, r'^    tibia: 0\.4$', i)
    l[j] = mark('    tibia: 1e-12', 'legs.link_masses.tibia')


@variant('no_half_width', 'coxa pivots on the centre line')
def _(l):
    i = find(l, r'^  pivot_half_width:'); l[i] = mark('  pivot_half_width: 0', 'legs.pivot_half_width')


@variant('crowded_pivots', 'coxa pivots 1 mm apart')
def _(l):
    i = find(l, r'^  pivot_spacing:'); l[i] = mark('  pivot_spacing: 0.001', 'legs.pivot_spacing')


@variant('fat_links', 'links 2 m in radius')
def _(l):
    i = find(l, r'^  link_radius:'); l[i] = mark('  link_radius: 2', 'legs.link_radius')


@variant('links_overlap', 'links thicker than the pivots are apart')
def _(l):
    i = find(l, r'^  pivot_spacing:'); l[i] = '  pivot_spacing: 0.1'
    j = find(l, r'^  link_radius:'); l[j] = mark('  link_radius: 0.06', 'legs.link_radius')


@variant('no_workspace', 'neighbour buffers that leave the front leg no workspace')
def _(l):
    i = find(l, r'^  neighbour_buffer:'); l[i] = mark('  neighbour_buffer: 0.3', 'stance.neighbour_buffer')
    for _ in range(2):
        j = find(l, r'foothold_splay: 0\.21'); l[j] = '      foothold_splay: 0.0'


@variant('buffer_too_wide', 'a 5 m neighbour buffer')
def _(l):
    i = find(l, r'^  neighbour_buffer:'); l[i] = mark('  neighbour_buffer: 5', 'stance.neighbour_buffer')


@variant('weak_actuator', 'an actuator of 1e-9 N')
def _(l):
    i = find(l, r'^  peak_force:'); l[i] = mark('  peak_force: 1e-9', 'actuator.peak_force')
    j = find(l, r'^  continuous_force:'); l[j] = '  continuous_force: 1e-9'


@variant('second_document', 'a second YAML document after ---')
def _(l):
    l.extend([mark('---', '-'), 'name: another'])
