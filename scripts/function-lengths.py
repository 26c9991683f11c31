#!/usr/bin/env python3
"""Lists the C++ functions longer than a limit (default 80 lines) in the files given, longest first: brace matching over
the code with comments, strings and preprocessor lines blanked. Usage: scripts/function-lengths.py [--limit N] FILE..."""
import re
import sys

LIMIT = 80
args = sys.argv[1:]
if args[:1] == ["--limit"]:
    LIMIT, args = int(args[1]), args[2:]


def strip(src):
    out=[];i=0;n=len(src)
    while i<n:
        c=src[i]
        if src.startswith('//',i):
            j=src.find('\n',i); j=n if j<0 else j; out.append(' '*(j-i)); i=j
        elif src.startswith('/*',i):
            j=src.find('*/',i)+2; out.append(re.sub(r'[^\n]',' ',src[i:j])); i=j
        elif c=='R' and src.startswith('R"',i):
            m=re.match(r'R"([^(]*)\(',src[i:]); d=m.group(1); j=src.find(')'+d+'"',i)+len(d)+2
            out.append(re.sub(r'[^\n]',' ',src[i:j])); i=j
        elif c in '"\'':
            j=i+1
            while j<n and src[j]!=c:
                j+=2 if src[j]=='\\' else 1
            out.append(' '*(j+1-i)); i=j+1
        else: out.append(c); i+=1
    return ''.join(out)
res=[]
for f in args:
    s=strip(re.sub(r"(?m)^\s*#.*$", lambda m: " "*len(m.group(0)), open(f).read()))
    depth=0; start=None; fdepth=None; head_start=0
    for i,c in enumerate(s):
        if c=='{':
            head=s[head_start:i]
            if start is None and ')' in head and not re.search(r'\b(namespace|struct|class|enum|union)\b',head.split('(')[0]) and not re.search(r'=\s*$',head) and not re.search(r'\b(if|for|while|switch)\s*\(',head):
                start=i; fdepth=depth; name=head.strip().split('(')[0].split()[-1] if head.strip().split('(')[0].split() else '?'
            depth+=1; head_start=i+1
        elif c=='}':
            depth-=1; head_start=i+1
            if start is not None and depth==fdepth:
                a=s.count('\n',0,start)+1; b=s.count('\n',0,i)+1
                res.append((b-a+1,f,a,name)); start=None
        elif c==';':
            head_start=i+1
for r in sorted(res,reverse=True):
    if r[0] > LIMIT:
        print(*r)
sys.exit(1 if any(r[0] > LIMIT for r in res) else 0)
