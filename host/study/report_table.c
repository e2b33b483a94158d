/* The results table and the script that sorts and filters it (report_table.h). */
#include "study/report_table.h"

#include <stdlib.h>

const char *const hfr_report_table_style =
    ".scroll{overflow-x:auto;max-width:100%;border:1px solid #ddd}\n"
    "table.results{font-size:0.75em;margin:0}table.results td,table.results th{padding:0.15em 0.3em}\n"
    "table.results th{cursor:pointer;vertical-align:bottom;min-width:3em}\n"
    "table.results td{max-width:16em;overflow-wrap:anywhere}\n"
    "table.results th[aria-sort=ascending]::after{content:' \\25B2'}\n"
    "table.results th[aria-sort=descending]::after{content:' \\25BC'}\n"
    "#results-filter{margin:0.3em 0;width:20em}\n";

/* Sorting: numbers (a cell that reads whole as one) before text, each in its own order, empty
 * cells last; a stable sort, so equal rows keep the file's order. */
static const char *const script =
    "(function(){\n"
    "var table=document.getElementById('results-table'),box=document.getElementById('results-filter');\n"
    "var body=table.tBodies[0],heads=table.tHead.rows[0].cells,state={col:-1,desc:false};\n"
    "function key(row,c){var s=row.cells[c].textContent.trim();"
    "var n=s===''?NaN:Number(s);return {empty:s==='',num:!isNaN(n),n:n,s:s};}\n"
    "function cmp(a,b){if(a.empty!==b.empty)return a.empty?1:-1;if(a.num!==b.num)return a.num?-1:1;\n"
    "if(a.num)return a.n-b.n;return a.s.localeCompare(b.s,undefined,{numeric:true});}\n"
    "function sortBy(c,desc){var rows=Array.prototype.slice.call(body.rows);\n"
    "var keyed=rows.map(function(r,i){return {r:r,i:i,k:key(r,c)};});\n"
    "keyed.sort(function(a,b){var d=cmp(a.k,b.k);if(a.k.empty||b.k.empty)return d||a.i-b.i;"
    "return (desc?-d:d)||a.i-b.i;});\n"
    "keyed.forEach(function(x){body.appendChild(x.r);});\n"
    "for(var i=0;i<heads.length;i++)heads[i].removeAttribute('aria-sort');\n"
    "heads[c].setAttribute('aria-sort',desc?'descending':'ascending');state.col=c;state.desc=desc;}\n"
    "function filter(text){var words=text.toLowerCase().split(/\\s+/).filter(Boolean),shown=0;\n"
    "Array.prototype.forEach.call(body.rows,function(r){var t=r.textContent.toLowerCase();\n"
    "var ok=words.every(function(w){return t.indexOf(w)>=0;});r.hidden=!ok;shown+=ok;});\n"
    "document.getElementById('results-shown').textContent=shown+' of '+body.rows.length+' rows';}\n"
    "Array.prototype.forEach.call(heads,function(h,c){h.title='sort by '+h.textContent;"
    "h.addEventListener('click',function(){sortBy(c,state.col===c&&!state.desc);});});\n"
    "box.addEventListener('input',function(){filter(box.value);});\n"
    "var hash=decodeURIComponent(location.hash.slice(1));\n"
    "hash.split('&').forEach(function(part){var eq=part.indexOf('=');if(eq<0)return;\n"
    "var name=part.slice(0,eq),value=part.slice(eq+1);\n"
    "if(name==='filter'){box.value=value;filter(value);}\n"
    "if(name==='sort'){var desc=/:desc$/.test(value),col=value.replace(/:(desc|asc)$/,'');\n"
    "for(var i=0;i<heads.length;i++)if(heads[i].getAttribute('data-column')===col)sortBy(i,desc);}});\n"
    "filter(box.value);\n"
    "})();\n";


/* A header that may break after each '_' (long column names are what made the table wide). */
static void header(HfrReportText *t, const char *name)
{
    hfr_report_text_append(t, "<th data-column=\"");
    hfr_report_text_escape(t, name);
    hfr_report_text_append(t, "\">");
    for (const char *p = name; *p; p++) {
        char one[2] = {*p, '\0'};
        hfr_report_text_escape(t, one);
        if (*p == '_' && p[1])
            hfr_report_text_append(t, "<wbr>");
    }
    hfr_report_text_append(t, "</th>");
}

void hfr_report_table_results(HfrReportText *t, const HfrReportResults *r)
{
    int skip = hfr_report_results_column(r, "config");
    hfr_report_text_append(t, "<h2 id=\"results\">All results</h2>\n<p>One row per configuration, "
                              "as in <code>results.csv</code> (the <code>config</code> key is the "
                              "scene, map, angle, technique, steps, refine and size together; "
                              "units in docs/compare.md). Click a header to sort by it (again: "
                              "descending); the box keeps the rows holding all its words.</p>\n"
                              "<p><input id=\"results-filter\" type=\"search\" placeholder=\"filter rows, "
                              "e.g. pom 30\" aria-label=\"filter rows\"> <span id=\"results-shown\"></span></p>\n"
                              "<div class=\"scroll\"><table class=\"results\" id=\"results-table\">\n<thead><tr>");
    for (int c = 0; c < r->column_count; c++)
        if (c != skip)
            header(t, r->columns[c]);
    hfr_report_text_append(t, "</tr></thead>\n<tbody>\n");
    for (int i = 0; i < r->row_count; i++) {
        hfr_report_text_append(t, "<tr>");
        for (int c = 0; c < r->column_count; c++)
            if (c != skip)
                hfr_report_text_cell(t, r->rows[i].fields[c]);
        hfr_report_text_append(t, "</tr>\n");
    }
    hfr_report_text_append(t, "</tbody>\n</table></div>\n<script>\n");
    hfr_report_text_append(t, script);
    hfr_report_text_append(t, "</script>\n");
}
