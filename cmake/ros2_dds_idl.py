#!/usr/bin/env python3
"""Turns the IDL that ROS 2's msg2idl writes for a .msg into the names ROS 2's DDS middleware
(rmw_cyclonedds_cpp) gives the type on the wire: pkg::msg::Name becomes pkg::msg::dds_::Name_.

  module msg {            ->  module msg { module dds_ {   (closed again after msg's body)
  struct Name {           ->  struct Name_ {
  pkg::msg::Other         ->  pkg::msg::dds_::Other_
  @verbatim(comment ...)  ->  // comment lines (idlc skips @verbatim with a warning)

and an include guard around it all (msg2idl writes none; a message that includes two others
which share a third would declare it twice).

Constants modules (Name_Constants) keep their names, inside dds_. Includes of another package's
IDL must name one of the hand-written standard types (--std); the include is kept as it is, as
those files lie under the same include root as the generated ones.

usage: ros2_dds_idl.py IN.idl OUT.idl --package PKG [--std pkg/msg/Name.idl ...]
"""
import argparse
import os
import re
import sys

STRING = r'"(?:[^"\\\n]|\\.)*"'
VERBATIM = re.compile(r'([ \t]*)@verbatim\s*\(\s*language\s*=\s*"comment"\s*,\s*text\s*=\s*((?:' + STRING
                      + r'\s*)+)\)[ \t]*\n')


def unescape(literal):
    return re.sub(r'\\(.)', lambda m: {'n': '\n', 't': '\t'}.get(m.group(1), m.group(1)), literal[1:-1])


def verbatim_to_comments(text):
    def comment(m):
        body = ''.join(unescape(s) for s in re.findall(STRING, m.group(2)))
        return ''.join(f'{m.group(1)}// {line}'.rstrip() + '\n' for line in body.split('\n'))
    return VERBATIM.sub(comment, text)


def code_mask(text):
    """True for each character that is code: not in a string literal, a comment or a directive."""
    mask = [True] * len(text)
    pattern = re.compile(STRING + r'|//[^\n]*|/\*[\s\S]*?\*/|^[ \t]*#[^\n]*', re.MULTILINE)
    for m in pattern.finditer(text):
        mask[m.start():m.end()] = [False] * (m.end() - m.start())
    return mask


def in_code(mask, m):
    return mask[m.start()]


def wrap_module_msg(text):
    mask = code_mask(text)
    opening = next((m for m in re.finditer(r'\bmodule\s+msg\s*\{', text) if in_code(mask, m)), None)
    if opening is None:
        sys.exit('ros2_dds_idl.py: no "module msg {" in the input')
    depth = 0
    for i in range(opening.end() - 1, len(text)):
        if not mask[i]:
            continue
        if text[i] == '{':
            depth += 1
        elif text[i] == '}':
            depth -= 1
            if depth == 0:
                indent = re.search(r'[ \t]*$', text[:i]).group(0)
                return (text[:opening.end()] + ' module dds_ {' + text[opening.end():i] + '};\n'
                        + indent + text[i:])
    sys.exit('ros2_dds_idl.py: "module msg {" is not closed')


def substitute_in_code(pattern, replacement, text):
    mask = code_mask(text)
    return re.sub(pattern, lambda m: m.expand(replacement) if in_code(mask, m) else m.group(0), text)


def check_includes(text, package, std):
    for m in re.finditer(r'^[ \t]*#include\s+"([^"]+)"', text, re.MULTILINE):
        path = m.group(1)
        if path.split('/')[0] != package and path not in std:
            sys.exit(f'ros2_dds_idl.py: {path} is another package\'s type with no hand-written IDL '
                     f'(known: {", ".join(sorted(std)) or "none"}): write it field for field as ROS 2 defines it')


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('input')
    parser.add_argument('output')
    parser.add_argument('--package', required=True)
    parser.add_argument('--std', nargs='*', default=[], help='hand-written IDL of other packages, as included')
    args = parser.parse_args()
    with open(args.input, encoding='utf-8') as f:
        text = f.read()
    check_includes(text, args.package, set(args.std))
    text = verbatim_to_comments(text)
    text = wrap_module_msg(text)
    text = substitute_in_code(r'\bstruct\s+(\w+)\s*\{', r'struct \1_ {', text)
    text = substitute_in_code(r'\b(\w+)::msg::(\w+)\b', r'\1::msg::dds_::\2_', text)
    guard = re.sub(r'\W', '_', f'{args.package}__msg__{os.path.basename(args.input)}').upper()
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    with open(args.output, 'w', encoding='utf-8') as f:
        f.write('// ROS 2 DDS names (pkg::msg::dds_::Name_) by cmake/ros2_dds_idl.py, from the IDL of msg2idl:\n')
        f.write(f'#ifndef {guard}\n#define {guard}\n{text}\n#endif  // {guard}\n')


if __name__ == '__main__':
    main()
